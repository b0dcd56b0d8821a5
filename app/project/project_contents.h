#pragma once
// The project's sections read into core's types (docs/formats.md, `styleirl-project/1`):
// - an environment entry is a `styleirl-environment/1` object (its "format" may be left out);
// - an example entry is a `styleirl-scenario-examples/1` example (name, environment, start,
//   clips), optionally with the "style" it shows;
// - a style entry is a `styleirl-style/1` object whose "name" is the style's name.
// read_contents refuses the first entry that does not read, with one message naming it
// ("environment 'Crates': ..."); unknown keys are warnings, as in the files they come from.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/project/project_data.h"
#include "core/motion/graph/motion_library.h"
#include "core/scenario/clip_library.h"
#include "core/scenario/environment.h"
#include "core/scenario/examples.h"
#include "core/util/result.h"

namespace styleirl::studio {

// A style as the project keeps it: the reward weights and where they came from.
struct ProjectStyle {
  std::string name;
  ScenarioKind scenario = ScenarioKind::kMap;
  std::vector<std::string> features;    // the weights' feature names; empty: not given
  std::vector<double> weights;          // finite, not all zero
  std::vector<std::string> priority;    // tie-breaking order (feature names); empty: index order
  std::vector<std::string> trained_on;  // environment names the examples came from
  std::vector<std::string> examples;    // example names it was learned from
};

struct ProjectContents {
  std::vector<Environment> environments;
  std::vector<ScenarioExample> examples;
  std::vector<std::string> example_styles;  // per example: its "style", or empty
  std::vector<ProjectStyle> styles;
  std::vector<std::string> warnings;

  const Environment* environment(const std::string& name) const;
  const ProjectStyle* style(const std::string& name) const;
};

Result<ProjectContents> read_contents(const ProjectData& data);

// The project's motion library, loaded as its motion_library entry says (segment, mirror,
// graph threshold), with the clips' names core/scenario gives them. Fails naming the library.
// load imports each file (LibraryOptions::load; unset: in this process): the studio and the
// command-line tool import in a child process.
Result<std::shared_ptr<const ClipLibrary>> load_project_clips(
    const ProjectData& data, const decltype(LibraryOptions::load)& load = {});

}  // namespace styleirl::studio
