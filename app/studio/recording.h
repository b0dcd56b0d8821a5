#pragma once
// Recording: an example being recorded, in MDP terms (issue 18, "Recording examples"). It holds
// the state the next clip is chosen in and the steps taken so far; step() reads one input,
// turns it into the clip choice rule's terms (core/scenario/steering.h) and takes the clip the
// rule picks. No timing and no Qt: DriveSession calls step() shortly before each clip boundary,
// the tests call it directly.
//
// The stick's direction is in the view's frame (x right, y away from the camera); view_yaw is
// the camera's yaw (render/camera.h), which turns it into a world heading. On a map the rule
// steers toward that heading. In navigation the stick sets the desired direction the state
// holds: while steering, the state's desired-direction slot becomes the stick's direction
// relative to the character, so the recording is a chain of pieces, each a valid trajectory of
// the MDP with one desired direction (examples() gives one example per piece).

#include <memory>
#include <string>
#include <vector>

#include "app/studio/input/input_state.h"
#include "core/mdp/trajectory.h"
#include "core/scenario/examples.h"
#include "core/scenario/scenario_mdp.h"
#include "core/scenario/steering.h"

namespace styleirl::studio {

struct RecordedStep {
  StateId state = 0;  // where the clip was chosen (after the stick set navigation's direction)
  int action = -1;
  int clip = -1;  // ScenarioMdp::clip() index
  InputState input;
  double direction = 0;    // the rule's desired direction, relative to the facing (radians)
  bool new_piece = false;  // navigation: the desired direction changed here
};

// The world heading of a stick direction seen from a camera of yaw view_yaw; (0, 0) gives 0.
double stick_heading(float x, float y, double view_yaw);

class Recording {
 public:
  // start must be a state of mdp; facing is the character's world heading there (a map's state
  // knows it; navigation's world_pose(start).heading puts the desired direction at world +Z).
  Recording(std::shared_ptr<const ScenarioMdp> mdp, StateId start);

  const ScenarioMdp& mdp() const { return *mdp_; }
  const std::shared_ptr<const ScenarioMdp>& mdp_ptr() const { return mdp_; }
  StateId start() const { return start_; }
  StateId state() const { return state_; }
  double facing() const { return facing_; }
  // The goal is reached (a map's absorbing state): no clip is offered any more.
  bool finished() const;

  // The state the rule would choose in for this input, and the rule's input there.
  StateId steered_state(const InputState& in, double view_yaw) const;
  SteeringInput steering(const InputState& in, double view_yaw) const;
  // What step() would take now (the viewport's "next clip"); action -1 when finished().
  ClipScore preview(const InputState& in, double view_yaw) const;
  // Takes one step; action -1 (nothing recorded) when finished().
  RecordedStep step(const InputState& in, double view_yaw);

  const std::vector<RecordedStep>& steps() const { return steps_; }
  // The steps as one trajectory of the MDP from start(): the clips played in order, which is
  // what the viewport bakes (navigation's pieces differ only in the desired direction).
  Trajectory playback_trajectory() const;
  // The pieces as storable examples, named name, "name (2)", ...; empty with no step.
  std::vector<ScenarioExample> examples(const std::string& name) const;
  // The pieces as trajectories (what examples() encode back to).
  std::vector<Trajectory> pieces() const;

 private:
  std::shared_ptr<const ScenarioMdp> mdp_;
  StateId start_, state_;
  double facing_;
  std::vector<RecordedStep> steps_;
};

}  // namespace styleirl::studio
