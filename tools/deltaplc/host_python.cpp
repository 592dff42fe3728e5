#include "host_python.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "command.hpp"

namespace deltaplc::cli {

int exec_host_python(const char* who, const char* module, const std::vector<std::string>& args) {
  const std::string pythonpath = std::string(DELTAPLC_HMI_SOURCE) + ":" + DELTAPLC_LCMTYPES_PYTHON;
  setenv("PYTHONPATH", pythonpath.c_str(), 1);
  std::vector<std::string> argv_s = {DELTAPLC_HMI_PYTHON, "-m", module};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::fprintf(stderr, "%s: cannot run %s (run `make deps`): ", who, DELTAPLC_HMI_PYTHON);
  std::perror(nullptr);
  return kExitInternal;
}

}  // namespace deltaplc::cli
