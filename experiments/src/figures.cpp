#include "deltaplc/experiments/report.hpp"
namespace deltaplc::experiments {
std::vector<std::string> write_figures(const std::string&, const Study&) { return {}; }
}
