// The command-line conventions every program of the project shares (README "Exit status"):
// --help shows each option's default; a command line that does not parse (an unknown option, a
// value that is not a number, a missing value or a missing required option) is one line on
// stderr naming the option and the value, and exit status 2; --help exits 0.
//
//   CLI::App app{"..."};
//   gait::use_command_line_conventions(app);   // before the options are added
//   ... app.add_option(...) ...
//   if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
//
// Header-only, with CLI11 its only dependency: the generator (generator/main.cpp) follows the same
// conventions, and it builds the kernels the runtime's libraries link, so it cannot link them.
#pragma once
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>

namespace gait {

inline constexpr int kCommandLineError = 2;  // bad input (runtime/interface/exit_status.hpp's exit_bad_input is this)

// Options added after this call show their variable's value at that point as their default.
inline void use_command_line_conventions(CLI::App& app) { app.option_defaults()->always_capture_default(); }

// Parses; empty when the program should go on, else the exit status to return.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string program = argc > 0 ? argv[0] : "";
    program = program.substr(program.find_last_of('/') + 1);
    std::cerr << program << ": " << e.what() << " (" << program << " --help lists the options)\n";
    return kCommandLineError;
  }
}

// The command line as one line, words joined by spaces (the reports' "command").
inline std::string command_line_text(int argc, char** argv) {
  std::string cmd;
  for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + std::string(argv[i]);
  return cmd;
}

}  // namespace gait
