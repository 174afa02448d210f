// `mapray bake`: every baked solid texture's grid as a .vdb file, every captured environment
// map as an .exr file.
#include <cstdio>
#include <string>

#include "renderer/cli/command.h"
#include "renderer/cli/common_options.h"
#include "renderer/commands/bake.h"

namespace mapray::cli {

namespace {

class BakeCommand final : public Command {
 public:
  explicit BakeCommand(CLI::App& parent)
      : app_(parent.add_subcommand("bake",
                                   "Write every baked solid texture's grid as a .vdb file and "
                                   "every captured environment map as an .exr file")) {
    app_->add_option("scene", scene_path_, "Scene file (.toml)")->required();
    app_->add_option("-o,--output", output_,
                     "Output folder (NAME.vdb per texture, NAME.exr per environment map)")
        ->required();
    common_.add_to(*app_);
  }
  bool chosen() const override { return bool(*app_); }

  int run() override {
    const BakeResult result =
        run_bake(scene_path_, common_.overrides(), output_, common_.render_options("bake"));
    if (!common_.quiet) std::printf("%s", result.summary.c_str());
    return 0;
  }

 private:
  CLI::App* app_;
  CommonOptions common_;
  std::string scene_path_, output_;
};

}  // namespace

std::unique_ptr<Command> add_bake_command(CLI::App& app) {
  return std::make_unique<BakeCommand>(app);
}

}  // namespace mapray::cli
