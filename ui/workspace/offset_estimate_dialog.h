#pragma once
// Analysis > Estimate offset: what the stops and the music suggest for the clocks
// (analysis/offset_estimate.h), shown before anything changes. The master applies the best
// mapping or the runner-up (typically one beat away, the ambiguity of a steady dance) or keeps the
// clocks as they are. Applying is one undo step (ReviewSession::setClocks).
#include <optional>

#include <QString>

#include "analysis/offset_estimate.h"

class QWidget;

namespace kp::ui {

// The message for `estimate` (the box's text), given the clocks now in use.
QString offset_estimate_text(const OffsetEstimate& estimate, const TimeMapping& current);

// Asks (a modal box, object name "offsetEstimate"); the mapping chosen, or none.
std::optional<TimeMapping> ask_offset_estimate(QWidget* parent, const OffsetEstimate& estimate,
                                               const TimeMapping& current);

}  // namespace kp::ui
