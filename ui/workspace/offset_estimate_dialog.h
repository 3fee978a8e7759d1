#pragma once
// Analysis > Estimate offset: what the stops and the music suggest for the clocks
// (analysis/offset_estimate.h), shown before anything changes. The master applies the best
// mapping or the runner-up (typically one beat away, the ambiguity of a steady dance) or keeps the
// clocks as they are. Applying is one undo step (ReviewSession::setClocks).
#include <optional>

#include <QCoreApplication>
#include <QString>

#include "analysis/offset_estimate.h"

class QWidget;

namespace kp::ui {

class OffsetEstimateDialog {
  Q_DECLARE_TR_FUNCTIONS(kp::ui::OffsetEstimateDialog)
public:
  // The message for `estimate` (the box's text), given the clocks now in use.
  static QString text(const OffsetEstimate& estimate, const TimeMapping& current);
  // Asks (a modal box, object name "offsetEstimate"); the mapping chosen, or none.
  static std::optional<TimeMapping> ask(QWidget* parent, const OffsetEstimate& estimate,
                                        const TimeMapping& current);

private:
  static QString mappingText(const TimeMapping& mapping);
};

}  // namespace kp::ui
