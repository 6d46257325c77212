// poleguard_draw_world: the top-down picture of a world file or a generated world (FAMILY:SEED), with
// the start pose; several worlds side by side with more than one --world.
//   poleguard_draw_world --world corridor:1000 [--world office:7 ...] --output worlds.png
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/simulator/world_file.hpp"
#include "poleguard/simulator/world_picture.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"Draw worlds from above"};
  poleguard::standardFlags(app);
  std::vector<std::string> specs;
  std::string output;
  app.add_option("-w,--world", specs, "world file or FAMILY:SEED (repeatable)")->required();
  app.add_option("-o,--output", output, "PNG to write")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<cv::Mat> pictures;
    int height = 0;
    for (const auto& spec : specs) {
      const World world = loadWorld(spec);
      pictures.push_back(topDownPicture(world, RobotParams{}, {}, {}, spec + ": " + world.description));
      height = std::max(height, pictures.back().rows);
    }
    for (auto& p : pictures)
      if (p.rows < height) cv::copyMakeBorder(p, p, 0, height - p.rows, 0, 6, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    cv::Mat out;
    cv::hconcat(pictures, out);
    if (!cv::imwrite(output, out)) throw std::runtime_error("cannot write " + output);
    std::printf("wrote %s (%zu worlds)\n", output.c_str(), specs.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_draw_world: %s\n", e.what());
    return 2;
  }
}
