// The subcommand table. A new subcommand: add cmd_<name>.cpp defining `k<Name>Command`, declare it
// here, append it to the list, and add the file to CMakeLists.txt.
#include "command.hpp"

namespace deltaplc::cli {

extern const Command kKinCommand;  // cmd_kin.cpp
extern const Command kDynCommand;  // cmd_dyn.cpp
extern const Command kPlanCommand;  // cmd_plan.cpp
extern const Command kHmiCommand;  // cmd_hmi.cpp (issue 15)
extern const Command kBuildCommand;     // cmd_build.cpp (issue 11)
extern const Command kDownloadCommand;  // cmd_download.cpp (issue 11)

const std::vector<const Command*>& all_commands() {
  static const std::vector<const Command*> list = {&kKinCommand, &kDynCommand, &kPlanCommand, &kHmiCommand, &kBuildCommand,
                                                      &kDownloadCommand};
  return list;
}

}  // namespace deltaplc::cli
