// FROZEN COPY for bench/sim/bench_plant_step.cpp only: sim/…/plant/params.cpp as of commit c165459 (before the
// speed work of issue 5), namespace renamed to plant_baseline, so that one benchmark run can compare
// the old and the current plant. Not used by anything else; do not edit.
#include "params.hpp"

namespace deltaplc::sim::plant_baseline {

RobotPlantParams plant_params(ParameterSet set, bool friction) {
  RobotPlantParams p;
  switch (set) {
    case ParameterSet::robot: p.robot = robot_params(); break;
    case ParameterSet::sim_plant: p.robot = sim_plant_params(); break;
    case ParameterSet::sim_controller: p.robot = sim_controller_params(); break;
  }
  p.robot.friction = friction ? robot_params().friction : FrictionParams{0.0, 0.0};
  return p;
}

}  // namespace deltaplc::sim::plant_baseline
