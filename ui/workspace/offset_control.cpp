#include "workspace/offset_control.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>

namespace kp::ui {

namespace {
constexpr double kNudgeMs = 10.0;
}

OffsetControl::OffsetControl(QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      spin_(new QDoubleSpinBox(this)),
      earlier_(new QToolButton(this)),
      later_(new QToolButton(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(earlier_);
  layout->addWidget(spin_);
  layout->addWidget(later_);
  spin_->setRange(-600000.0, 600000.0);
  spin_->setDecimals(1);
  spin_->setSingleStep(1.0);
  spin_->setKeyboardTracking(false);  // one re-analysis per finished edit, not per digit
  label_->setBuddy(spin_);
  connect(spin_, &QDoubleSpinBox::valueChanged, this,
          [this](double ms) { emit offsetEdited(ms / 1000.0); });
  connect(earlier_, &QToolButton::clicked, this, [this] { nudge(-kNudgeMs / 1000.0); });
  connect(later_, &QToolButton::clicked, this, [this] { nudge(kNudgeMs / 1000.0); });
  retranslate();
}

void OffsetControl::retranslate() {
  label_->setText(tr("Music offset:"));
  spin_->setSuffix(tr(" ms"));
  spin_->setAccessibleName(tr("Music offset in milliseconds"));
  spin_->setToolTip(tr("Audio time = motion time + offset. Positive: the music starts earlier."));
  earlier_->setText(tr("−10"));
  earlier_->setAccessibleName(tr("Offset 10 ms less"));
  later_->setText(tr("+10"));
  later_->setAccessibleName(tr("Offset 10 ms more"));
}

double OffsetControl::offset() const {
  return spin_->value() / 1000.0;
}

void OffsetControl::setOffset(double seconds) {
  const QSignalBlocker block(spin_);
  spin_->setValue(seconds * 1000.0);
}

void OffsetControl::nudge(double delta_s) {
  spin_->setValue(spin_->value() + delta_s * 1000.0);
}

void OffsetControl::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace kp::ui
