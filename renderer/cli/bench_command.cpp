// `mapray bench`: the renderer against raw Embree traversal of the same rays.
#include <cstdio>
#include <string>

#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/commands/bench.h"

namespace mapray::cli {

namespace {

const std::string kDefaultScene = std::string(MAPRAY_SCENES_DIR) + "/bench/cornell.toml";

class BenchCommand final : public Command {
 public:
  explicit BenchCommand(CLI::App& parent)
      : app_(parent.add_subcommand(
            "bench", "Measure the renderer against raw Embree traversal of the same rays")) {
    app_->add_option("scene", scene_path_, "Scene file (default: " + kDefaultScene + ")");
    app_->add_option("-o,--output", output_, "Output folder")->required();
    app_->add_option("--repeats", repeats_, "Median of N timings")->check(CLI::Range(1, 100));
    app_->add_flag("--thread-scaling", thread_scaling_, "Also time 1..N threads");
    app_->add_flag("--stages", stages_, "Also time the render's stages (cycles per pixel)");
    common_.add_to(*app_);
  }
  bool chosen() const override { return bool(*app_); }

  int run() override {
    BenchOptions options;
    options.out_dir = output_;
    options.render = common_.render_options("bench");
    options.repeats = repeats_;
    options.thread_scaling = thread_scaling_;
    options.stages = stages_;
    const std::string summary =
        run_bench(scene_path_.empty() ? kDefaultScene : scene_path_, common_.overrides(), options);
    if (!common_.quiet) std::printf("%s\n", summary.c_str());
    return 0;
  }

 private:
  CLI::App* app_;
  CommonOptions common_;
  std::string scene_path_, output_;
  int repeats_ = 5;
  bool thread_scaling_ = false;
  bool stages_ = false;
};

}  // namespace

std::unique_ptr<Command> add_bench_command(CLI::App& app) {
  return std::make_unique<BenchCommand>(app);
}

}  // namespace mapray::cli
