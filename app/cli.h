// Command-line plumbing shared by the lucent commands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/settings.h"
#include "scene/scene.h"

namespace lucent::app {

// Thrown for bad command lines (exit code 2); lucent::Error is for bad input files and runtime failures (exit 1).
struct UsageError {
  std::string message;
};

class Args {
 public:
  Args(int argc, char** argv, int first);
  bool flag(const std::string& name);                         // --name
  std::optional<std::string> value(const std::string& name);  // --name VALUE (last one wins)
  std::vector<std::string> values(const std::string& name);   // every --name VALUE, in order
  std::optional<int> intValue(const std::string& name, int min, int max);
  std::optional<float> floatValue(const std::string& name);  // a finite number
  std::vector<std::string> positional();                     // what is left; rejects unknown options
 private:
  std::vector<std::string> args_;
  std::vector<bool> used_;
};

// Options every rendering command takes: --preset NAME (applied first), --settings FILE (then) and --set key=value
// (last, in order).
Settings settingsFromArgs(Args& args);
// The scene named on the command line, or the built-in default scene.
// The scene file named (at most one; the built-in scene when none), lit by `environment` (--environment FILE, read
// before positional()) when given: its equirectangular map (scene/environment.h), and then no default sun.
// sky (--sky): instead, the clear sky of the file's own sun (scene/environment.h setSkyOfSun).
Scene sceneFromArgs(const std::vector<std::string>& positional,
                    const std::optional<std::string>& environment = std::nullopt, bool sky = false);

// --animation N and --time T: the scene posed at T seconds of its animation N (default 0) before anything renders
// it; without --time the nodes stand as the file places them.
struct PoseArgs {
  int animation = 0;
  std::optional<float> time;
};
PoseArgs poseFromArgs(Args& args);
void applyPose(const PoseArgs& pose, Scene& scene);  // UsageError when the scene has no such animation

// The commit the executable was built from (cmake/WriteCommit.cmake): "abc1234", "abc1234-dirty" or "unknown".
const char* buildCommit();

int runRender(int argc, char** argv);
int runInfo(int argc, char** argv);
int runView(int argc, char** argv);
int runReference(int argc, char** argv);
int runCompare(int argc, char** argv);
int runBench(int argc, char** argv);

}  // namespace lucent::app
