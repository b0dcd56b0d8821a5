#pragma once
// What `styleirl project info` and `project check` report, and what the studio can show: every
// environment of a project built into its ScenarioMdp (core/scenario), every example replayed
// from its start in the environment it names (encode_example), every style's weights held
// against its scenario's features. Problems are collected, one line each naming the item, in
// the project's order (environments, examples, styles); a project is valid when there are none.

#include <memory>
#include <string>
#include <vector>

#include "app/project/project_contents.h"
#include "core/scenario/scenario_mdp.h"

namespace styleirl::studio {

struct ExampleStatus {
  std::string name, environment;
  int steps = 0;  // clips recorded
  bool replays = false;
  std::string problem;  // why it does not replay
};

struct ProjectInspection {
  ProjectContents contents;
  std::vector<bool> environment_builds;  // per environment
  std::vector<ExampleStatus> examples;
  std::vector<std::string> problems;
};

// Fails only when the project's entries do not read or its motion library does not load;
// everything else is a problem in the result. MDPs are built one at a time and let go.
// load: how the motion library's files are imported (load_project_clips).
Result<ProjectInspection> inspect_project(const ProjectData& data,
                                          const decltype(LibraryOptions::load)& load = {});

// The project environment called name built on clips, failing with a message naming it.
Result<std::shared_ptr<const ScenarioMdp>> build_environment(
    const ProjectContents& contents, const std::shared_ptr<const ClipLibrary>& clips,
    const std::string& name);

}  // namespace styleirl::studio
