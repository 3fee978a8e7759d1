#include "workspace/timeline_picture_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

namespace kp::ui {

TimelinePictureDialog::TimelinePictureDialog(TimelinePictureSize initial, bool with_resolution,
                                             QWidget* parent)
    : QDialog(parent), width_(new QSpinBox), height_(new QSpinBox), dpi_(new QSpinBox) {
  setWindowTitle(tr("Timeline picture"));
  auto* form = new QFormLayout(this);
  for (QSpinBox* box : {width_, height_}) {
    box->setRange(100, 20000);
    box->setSuffix(tr(" px"));
  }
  width_->setValue(initial.width);
  height_->setValue(initial.height);
  dpi_->setRange(36, 1200);
  dpi_->setSuffix(tr(" dpi"));
  dpi_->setValue(initial.dpi);
  form->addRow(tr("&Width:"), width_);
  form->addRow(tr("&Height:"), height_);
  if (with_resolution)
    form->addRow(tr("&Resolution:"), dpi_);
  else
    dpi_->hide();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

TimelinePictureSize TimelinePictureDialog::size() const {
  return {width_->value(), height_->value(), dpi_->value()};
}

}  // namespace kp::ui
