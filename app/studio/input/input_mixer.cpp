#include "app/studio/input/input_mixer.h"

#include <cassert>

namespace styleirl::studio {

void InputMixer::add(InputSource* source) {
  assert(source != nullptr);
  sources_.push_back({source, source->state()});
}

void InputMixer::poll(double seconds) {
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    Entry& entry = sources_[i];
    entry.source->poll(seconds);
    const InputState now = entry.source->state();
    if (now != entry.last && now != InputState{}) current_ = i;
    entry.last = now;
  }
}

InputState InputMixer::state() const {
  return sources_.empty() ? InputState{} : sources_[current_].last;
}

bool InputMixer::connected() const { return !sources_.empty() && current()->connected(); }

std::string InputMixer::description() const {
  return sources_.empty() ? "No input" : current()->description();
}

InputState pressed(const InputState& before, const InputState& now) {
  InputState edges;
  edges.jump = now.jump && !before.jump;
  edges.stop = now.stop && !before.stop;
  edges.run = now.run && !before.run;
  edges.record = now.record && !before.record;
  return edges;
}

}  // namespace styleirl::studio
