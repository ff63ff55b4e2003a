#!/usr/bin/env python3
"""The option vocabulary test (ctest: options-vocabulary): runs every tool's --help (and each
subcommand's) and fails where one option name is used with two meanings, that is with two help
texts. Every option that several tools share is declared once (tools/common/options.h), so its
help is the same everywhere; -o/--output, each tool's main output, names its own file kind.

  options_vocabulary.py BIN
"""

import re
import subprocess
import sys

COMMANDS = [["hull-gen"], ["rig-import", "thesis"], ["rig-import", "skeleton"],
            ["rig-import", "mjcf"], ["mocap-to-vectors"],
            ["train-controller"], ["simulate"], ["pose-query", "compare"], ["pose-query", "find"]]
EXEMPT = {"-h,--help", "--version", "-o,--output"}
OPTION = re.compile(r"^  (-[^ ]+(?:,[^ ]+)?)(?: [A-Z]+[^ ]*(?: \.\.\.)?)?(?: +(.*))?$")


def options_of(bin_dir, command):
    text = subprocess.run([f"{bin_dir}/{command[0]}"] + command[1:] + ["--help"], capture_output=True, text=True,
                          check=True).stdout
    options, name = {}, None
    for line in text.splitlines():
        match = OPTION.match(line)
        if match:
            name = match.group(1)
            # Whether a command requires the option is not part of its meaning.
            options[name] = re.sub(r"^REQUIRED\s+", "", (match.group(2) or "").strip())
        elif name and line.startswith(" " * 30):
            options[name] = (options[name] + " " + line.strip()).strip()
        else:
            name = None
    return options


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    meanings = {}
    for command in COMMANDS:
        for name, help_text in options_of(sys.argv[1], command).items():
            if name not in EXEMPT:
                meanings.setdefault(name, {}).setdefault(help_text, []).append(" ".join(command))
    clashes = {name: texts for name, texts in meanings.items() if len(texts) > 1}
    for name, texts in sorted(clashes.items()):
        print(f"{name} has {len(texts)} meanings:")
        for text, commands in texts.items():
            print(f"  {', '.join(commands)}: {text}")
    shared = sorted(name for name, texts in meanings.items() if sum(len(c) for c in texts.values()) > 1)
    print(f"{len(meanings)} option names in {len(COMMANDS)} commands; shared by several: {', '.join(shared)}")
    sys.exit(1 if clashes else 0)


if __name__ == "__main__":
    main()
