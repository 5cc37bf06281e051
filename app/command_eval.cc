#include <cstdio>
#include <string>

#include "app/commands.h"
#include "core/common/error.h"
#include "core/eval/trajectory_error.h"
#include "core/io/tum_trajectory.h"

namespace roomslam::app {

Command AddEvalCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand("eval", "absolute trajectory error of an estimate");
  struct Settings {
    std::string groundtruth, estimate;
    double max_difference = 0.02;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("--gt", s->groundtruth, "ground truth, TUM format")->required();
  command->add_option("--est", s->estimate, "estimate, TUM format")->required();
  command->add_option("--max-difference", s->max_difference,
                      "largest timestamp difference of an associated pair, s")->capture_default_str();
  return {command, [s] {
            const auto gt = ReadTumTrajectory(s->groundtruth);
            const auto est = ReadTumTrajectory(s->estimate);
            const AteResult ate = ComputeAte(gt, est, s->max_difference);
            if (ate.matched < 3) {
              throw InputError(s->estimate, 0,
                               "fewer than 3 poses match the ground truth's timestamps within " +
                                   std::to_string(s->max_difference) + " s");
            }
            std::printf("matched_poses=%d\nate_rmse_m=%.6f\nate_mean_m=%.6f\nate_median_m=%.6f\n"
                        "ate_max_m=%.6f\n",
                        ate.matched, ate.rmse, ate.mean, ate.median, ate.max);
          }};
}

}  // namespace roomslam::app
