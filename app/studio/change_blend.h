#pragma once
// ChangeBlend: the undo command for an edit of the blend dock: a style taken into or out of the
// blend, the blend switched on or off, or a slider moved. A slider's whole drag is one command
// (BlendDock pushes it when the slider is released); a slider moved by the keyboard pushes one
// per step, and consecutive steps of one slider merge.

#include <QMap>
#include <QStringList>
#include <QUndoCommand>

namespace styleirl::studio {

class BlendDock;

// What the blend dock shows: the styles in the blend (by name, in the project's order) and each
// style's slider value (0 to 100).
struct BlendState {
  bool on = false;
  QStringList chosen;
  QMap<QString, int> values;
  bool operator==(const BlendState&) const = default;
};

class ChangeBlend : public QUndoCommand {
 public:
  // slider: the style whose slider the keyboard moved (consecutive steps merge); empty for a
  // drag or another edit, which never merge.
  ChangeBlend(BlendDock* dock, const BlendState& before, const BlendState& after,
              const QString& slider, const QString& text);
  void undo() override;
  void redo() override;
  int id() const override { return slider_.isEmpty() ? -1 : 2000; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  BlendDock* dock_;
  BlendState before_, after_;
  QString slider_;
};

}  // namespace styleirl::studio
