#!/usr/bin/env python3
"""The option vocabulary test (ctest: options-vocabulary): runs every tool's --help (and each
subcommand's) and fails where one option name is used with two meanings:
- two help texts: every option that several tools share is declared once (tools/common/
  options.h), so its help is the same everywhere; -o/--output, each tool's main output, names
  its own file kind;
- two kinds of value: the same name takes the same type and choices everywhere (CLI11's
  TYPE:{choices} before the help; its default, after '=', may differ per tool);
- frames counted two ways: every option that names a frame counts from 1, and says so.

  options_vocabulary.py BIN
"""

import re
import subprocess
import sys

COMMANDS = [["hull-gen"], ["rig-import", "thesis"], ["rig-import", "skeleton"],
            ["rig-import", "mjcf"], ["mocap-to-vectors"],
            ["train-controller"], ["simulate"], ["pose-query", "compare"], ["pose-query", "find"]]
EXEMPT = {"-h,--help", "--version", "-o,--output"}
# An option line (indented further in an option group): its names, its value's type (e.g. TEXT:{a,b}=a, or INT:>= 1 with a space) and
# its help.
OPTION = re.compile(r"^ {2,4}(-[^ ]+(?:,[^ ]+)?)(?: ([A-Z]+[^ ]*(?: [0-9]+\b)?)(?: \.\.\.)?)?(?: +(.*))?$")
# Options that name one frame of a motion (not a rate, a time or a count of frames).
FRAME_OPTION = re.compile(r"^--(?:[a-z]+-)?frame(?:-[ab])?$")


def options_of(bin_dir, command):
    """{option: (its value's type and choices, its help text)} from the command's --help."""
    text = subprocess.run([f"{bin_dir}/{command[0]}"] + command[1:] + ["--help"], capture_output=True, text=True,
                          check=True).stdout
    options, name = {}, None
    for line in text.splitlines():
        match = OPTION.match(line)
        if match:
            name = match.group(1)
            kind = re.sub(r"(?<=[}A-Z])=.*$", "", match.group(2) or "FLAG")  # less the default
            # Whether a command requires the option is not part of its meaning.
            options[name] = (kind, re.sub(r"^REQUIRED\s+", "", (match.group(3) or "").strip()))
        elif name and line.startswith(" " * 30):
            kind, help_text = options[name]
            options[name] = (kind, (help_text + " " + line.strip()).strip())
        else:
            name = None
    return options


def frame_counting(name, kind, help_text):
    """What is wrong with how an option naming a frame counts (empty: nothing)."""
    if not FRAME_OPTION.match(name.split(",")[-1]):
        return ""
    if kind != "INT:>= 1" or "from 1" not in help_text:
        return f"{name} ({kind}): a frame counts from 1, and its help says 'from 1': {help_text}"
    return ""


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    meanings, wrong_frames = {}, []
    for command in COMMANDS:
        for name, (kind, help_text) in options_of(sys.argv[1], command).items():
            if name not in EXEMPT:
                meaning = f"{kind}: {help_text}"
                meanings.setdefault(name, {}).setdefault(meaning, []).append(" ".join(command))
            wrong = frame_counting(name, kind, help_text)
            if wrong:
                wrong_frames.append(f"{' '.join(command)}: {wrong}")
    clashes = {name: texts for name, texts in meanings.items() if len(texts) > 1}
    for name, texts in sorted(clashes.items()):
        print(f"{name} has {len(texts)} meanings:")
        for text, commands in texts.items():
            print(f"  {', '.join(commands)}: {text}")
    shared = sorted(name for name, texts in meanings.items() if sum(len(c) for c in texts.values()) > 1)
    print(f"{len(meanings)} option names in {len(COMMANDS)} commands; shared by several: {', '.join(shared)}")
    for wrong in wrong_frames:
        print(wrong)
    sys.exit(1 if clashes or wrong_frames else 0)


if __name__ == "__main__":
    main()
