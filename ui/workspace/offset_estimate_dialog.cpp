#include "workspace/offset_estimate_dialog.h"

#include <QMessageBox>
#include <QPushButton>

namespace kp::ui {

QString OffsetEstimateDialog::mappingText(const TimeMapping& m) {
  QString text = tr("offset %1 s").arg(m.offset_s, 0, 'f', 3);
  if (m.drift_ppm != 0.0) text += tr(", drift %1 ppm").arg(m.drift_ppm, 0, 'f', 0);
  return text;
}

QString OffsetEstimateDialog::text(const OffsetEstimate& e, const TimeMapping& current) {
  QString text = tr("Best: %1 (%2 of %3 stops on a beat).\nRunner-up: %4 (%5 stops on a beat).\n"
                    "Confidence %6 (0: the two are as good, 1: a clear win). Now: %7.")
                     .arg(mappingText(e.best.mapping))
                     .arg(e.best.stops_on_beats)
                     .arg(e.stops)
                     .arg(mappingText(e.second.mapping))
                     .arg(e.second.stops_on_beats)
                     .arg(e.confidence, 0, 'f', 2)
                     .arg(mappingText(current));
  // A dancer who stops on every beat at a steady tempo looks the same one beat later.
  if (e.confidence < 0.25)
    text += "\n" + tr("The two are close: play a few key poses with each before choosing.");
  text += "\n" + tr("The Onsets lane shows where the key poses would fall on the music: orange "
                    "with the best, dashed purple with the runner-up.");
  return text;
}

std::optional<TimeMapping> OffsetEstimateDialog::ask(QWidget* parent, const OffsetEstimate& e,
                                                     const TimeMapping& current) {
  QMessageBox box(QMessageBox::Question, tr("Estimated offset"), text(e, current),
                  QMessageBox::NoButton, parent);
  box.setObjectName(QStringLiteral("offsetEstimate"));
  QPushButton* best = box.addButton(tr("Apply &best"), QMessageBox::AcceptRole);
  QPushButton* second = box.addButton(tr("Apply &runner-up"), QMessageBox::AcceptRole);
  // No candidate a quarter beat away from the best: nothing to offer.
  second->setVisible(e.second.stops_on_beats > 0 || e.second.score > 0);
  box.addButton(QMessageBox::Cancel);
  best->setAccessibleName(tr("Apply the best offset"));
  second->setAccessibleName(tr("Apply the runner-up offset"));
  box.setDefaultButton(best);
  box.exec();
  if (box.clickedButton() == best) return e.best.mapping;
  if (box.clickedButton() == second) return e.second.mapping;
  return std::nullopt;
}

}  // namespace kp::ui
