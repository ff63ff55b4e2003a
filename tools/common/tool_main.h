#pragma once
// The shape of every sinew tool (after OpenUSD's usdcat): a struct Args holding every
// option, a Configure(CLI::App&, Args&) that declares them with help text and defaults,
// and a Run(const Args&) that does the work through lib/ and formats/. main() is one call
// to run_tool().

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "formats/text_file.h"
#include "lib/core/error.h"
#include "sinew_version.h"
#include "tools/common/usage_error.h"

namespace sinew {

// CLI11's help, with at least two spaces between an option and its description. Where an
// option's name fills its column but one, CLI11 leaves a single space, and neither a reader
// nor help2man (the manual pages) can tell where the name ends: such a description starts on
// the next line, as a longer name's does.
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option(const CLI::Option* option, bool is_positional) const override {
    std::string help = CLI::Formatter::make_option(option, is_positional);
    const std::size_t name =
        2 + make_option_name(option, is_positional).size() + make_option_opts(option).size();
    const std::size_t width = get_column_width();
    if (name + 1 == width && !make_option_desc(option).empty())
      help.replace(name, 1, "\n" + std::string(width, ' '));
    return help;
  }

  // --help-all (a tool with subcommands): each subcommand as paragraphs that help2man reads as
  // options, the name and description at the margin and the positionals and options right
  // below, where CLI11 indents them under headings of their own. Option groups as CLI11 has them.
  std::string make_expanded(const CLI::App* sub) const override {
    if (sub->get_name().empty()) return CLI::Formatter::make_expanded(sub);
    std::string out = "\n" + sub->get_name() + ": " + sub->get_description() + "\n";
    for (const CLI::Option* option :
         sub->get_options([](const CLI::Option* o) { return o->get_positional(); })) {
      out += make_option(option, true);
    }
    auto options_of = [this](const CLI::App* app) {
      std::string options;
      for (const CLI::Option* option : app->get_options([app](const CLI::Option* o) {
             return o->nonpositional() && o != app->get_help_ptr() && o != app->get_help_all_ptr();
           })) {
        options += make_option(option, false);
      }
      return options;
    };
    out += options_of(sub);
    for (const CLI::App* group :
         sub->get_subcommands([](const CLI::App* s) { return s->get_name().empty(); })) {
      out += "\n" + sub->get_name() + ", " + group->get_group() + " (" + group->get_description() +
             "):\n";
      out += options_of(group);
    }
    return out;
  }
};

// Prints a run's warnings, "tool: warning", bytes from the inputs escaped as in errors.
inline void print_warnings(const std::string& tool, const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings)
    std::cerr << tool << ": " << escape_control_bytes(warning) << "\n";
}

// Prints a usage error and the hint to --help; the exit status of one (2).
inline int usage_error(const std::string& tool, const std::string& message) {
  std::cerr << tool << ": " << message << "\n"
            << tool << ": run '" << tool << " --help' for the options\n";
  return 2;
}

// A tool's App as run_tool() parses with: sinew's help layout, defaults shown, --version.
inline void prepare_app(CLI::App& app, const std::string& name) {
  app.formatter(std::make_shared<HelpFormatter>());
  app.option_defaults()->always_capture_default();
  app.set_version_flag("--version", name + " (sinew) " SINEW_VERSION);
}

// Parses the command line into `app`'s options: CLI::ParseError (CLI::Success for --help and
// --version) or UsageError. An empty word is refused (an empty value is written --name=):
// CLI11 2.1 takes an empty word it does not read as an option's value for the name of an option
// group (whose name is empty) and loops for ever (`simulate RIG '' --noise 1`, after a flag,
// after `--`, after an option left without its value; found by fuzz/options.cpp).
inline void parse_command_line(CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] == '\0') {
      throw UsageError("argument " + std::to_string(i) +
                       " is empty: an empty value is written --name=");
    }
  }
  app.parse(argc, argv);
}

// Parses the command line into Args with `configure`, then calls `run`. Usage errors print
// "tool: message" and exit with 2 (UsageError too); errors in the inputs print "tool: file:line:
// message" and exit with 1.
// Every tool's --max-input-size: "BYTES", or a number with K, M, G or T (powers of 1024); 0 or
// anything else is a UsageError.
inline std::uint64_t parse_byte_count(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
  const std::string unit = text.substr(digits);
  const std::string units = "KMGT";
  const std::size_t power = unit.empty() ? 0 : units.find(unit) + 1;
  if (digits == 0 || digits > 12 || unit.size() > 1 || (!unit.empty() && power == 0) || power > 4)
    throw UsageError("--max-input-size: '" + text + "' is not a byte count (e.g. 2G, 512M)");
  const std::uint64_t bytes = std::stoull(text.substr(0, digits)) << (10 * power);
  if (bytes == 0) throw UsageError("--max-input-size: must be above 0");
  return bytes;
}

template <class Args, class Configure, class Run>
int run_tool(int argc, char** argv, const std::string& name, const std::string& description,
             Configure configure, Run run) {
  CLI::App app(description, name);
  prepare_app(app, name);
  Args args;
  configure(app, args);
  std::string max_input_size = "2G";
  app.add_option("--max-input-size", max_input_size,
                 "the most bytes one input may hold (K, M, G, T: powers of 1024); a larger input "
                 "is refused before it takes the machine's memory");
  // Given after a subcommand's name too (rig-import mjcf ... --max-input-size).
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) sub->fallthrough();
  try {
    parse_command_line(app, argc, argv);
    set_input_size_limit(parse_byte_count(max_input_size));
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(name, e.what());
  } catch (const UsageError& e) {
    return usage_error(name, e.what());
  }
  try {
    return run(args);
  } catch (const UsageError& e) {
    return usage_error(name, e.what());
  } catch (const Error& e) {
    std::cerr << name << ": " << e.describe() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << name << ": out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << name << ": internal error: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace sinew
