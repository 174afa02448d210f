// `mapray report homework`: the lecture's shadow-technique table, each cell measured.
#include <cstdio>
#include <string>

#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/commands/homework.h"
#include "renderer/integrator/frame.h"

namespace mapray::cli {

namespace {

class HomeworkCommand final : public Command {
 public:
  explicit HomeworkCommand(CLI::App& report)
      : app_(report.add_subcommand(
            "homework",
            "The lecture's shadow-technique table, each cell measured against exact rays")) {
    app_->add_option("--scenes", scenes_,
                     "Folder of the homework scenes (default: " + scenes_ + ")");
    app_->add_option("-o,--output", output_, "Output folder")->required();
    common_.add_to(*app_);
  }
  bool chosen() const override { return bool(*app_); }

  int run() override {
    HomeworkOptions options;
    options.scenes_dir = scenes_;
    options.out_dir = output_;
    options.threads = resolve_threads(common_.render_options("homework").threads);
    const std::string table = run_homework(options);
    if (!common_.quiet) std::printf("%s-> %s/homework.md\n", table.c_str(), output_.c_str());
    return 0;
  }

 private:
  CLI::App* app_;
  CommonOptions common_;
  std::string scenes_ = std::string(MAPRAY_SCENES_DIR) + "/shadows/homework";
  std::string output_;
};

}  // namespace

std::unique_ptr<Command> add_homework_command(CLI::App& report) {
  return std::make_unique<HomeworkCommand>(report);
}

}  // namespace mapray::cli
