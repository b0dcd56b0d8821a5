#pragma once
// InputMixer: several sources read as one (the studio's keyboard and gamepad together). The
// reading is that of the source touched last: the one whose reading most recently changed to
// something other than neutral. Until any is touched, the first source added is current.

#include <vector>

#include "app/studio/input/input_state.h"

namespace styleirl::studio {

class InputMixer final : public InputSource {
 public:
  // `source` is not owned and must outlive the mixer.
  void add(InputSource* source);

  // Polls every source, then moves to the one touched since the last poll (the later one in
  // the order added when several were).
  void poll(double seconds) override;
  InputState state() const override;
  bool connected() const override;
  std::string description() const override;
  InputSource* current() const { return sources_.empty() ? nullptr : sources_[current_].source; }

 private:
  struct Entry {
    InputSource* source;
    InputState last;
  };
  std::vector<Entry> sources_;
  std::size_t current_ = 0;
};

// The buttons that went down between two readings (direction and speed are left at zero): the
// studio toggles recording on `pressed(before, now).record`.
InputState pressed(const InputState& before, const InputState& now);

}  // namespace styleirl::studio
