// bench_canopen_bus: runs bench/canopen/uml_bench.py (user-mode Linux, vcan0) for bench/run_all.py.
#include <unistd.h>

#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> args = {"python3", DELTAPLC_UML_BENCH, DELTAPLC_BUILD_DIR};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> v;
  for (auto& a : args) v.push_back(a.data());
  v.push_back(nullptr);
  execvp("python3", v.data());
  return 127;
}
