// deltaplc — the subcommand interface.
//
// Each subcommand lives in its own cmd_<name>.cpp and exports one `Command`; commands.cpp lists
// them (adding `plan`, `experiments` or `hmi` later is one new file plus one line there).
// A subcommand receives the arguments after its name and returns the process exit status.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace deltaplc::cli {

/// Exit statuses shared by every subcommand (documented in `deltaplc --help`).
enum ExitStatus : int {
  kExitOk = 0,        ///< the ST library answered Ok
  kExitResult = 1,    ///< the ST library answered an error code (Unreachable, NotFinite, Singular)
  kExitUsage = 2,     ///< malformed command line (message on stderr, nothing on stdout)
  kExitInternal = 3,  ///< the ST code raised an IEC runtime fault (a bug in st_lib or stc)
  kExitOutput = 4,    ///< stdout could not be written (full disk, closed pipe): message on stderr
};

struct Command {
  const char* name;     ///< first word after `deltaplc`
  const char* summary;  ///< one line for `deltaplc --help`
  int (*run)(const std::vector<std::string>& args);
  void (*help)(std::FILE* out);
};

/// Every subcommand, in the order `deltaplc --help` lists them.
const std::vector<const Command*>& all_commands();

}  // namespace deltaplc::cli
