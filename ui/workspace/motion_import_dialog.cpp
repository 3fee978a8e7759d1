#include "workspace/motion_import_dialog.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "workspace/motion_preview.h"

namespace kp::ui {

namespace {
struct Unit {
  const char* label;
  double to_metres;
};
// CMU's ASF files use 1/0.45 inch (their documentation); the rest are the usual capture units.
constexpr Unit kUnits[] = {
    {"mm", 0.001}, {"cm", 0.01}, {"m", 1.0}, {"in", 0.0254}, {"in/0.45", 0.0254 / 0.45}};
}  // namespace

bool MotionImportDialog::needsAsking(const MotionFileInfo& info) {
  return !info.up_axis_stated || !info.units_stated || !info.frame_rate_stated;
}

MotionImportDialog::MotionImportDialog(std::shared_ptr<const MotionClip> clip,
                                       const MotionFileInfo& info, QWidget* parent)
    : QDialog(parent),
      clip_(std::move(clip)),
      info_(info),
      up_axis_(new QComboBox(this)),
      units_(new QComboBox(this)),
      rate_(new QDoubleSpinBox(this)),
      found_(new QLabel(this)),
      preview_(new MotionPreview(this)) {
  setWindowTitle(tr("Import motion"));
  up_axis_->addItem(tr("Z is up"), QStringLiteral("z"));
  up_axis_->addItem(tr("Y is up"), QStringLiteral("y"));
  up_axis_->addItem(tr("X is up"), QStringLiteral("x"));  // guessed for some captures
  up_axis_->setCurrentIndex(std::max(0, up_axis_->findData(QString::fromStdString(info.up_axis))));
  up_axis_->setAccessibleName(tr("Up axis"));
  int best = 2;
  for (int i = 0; i < int(std::size(kUnits)); ++i) {
    units_->addItem(QString::fromLatin1(kUnits[i].label), kUnits[i].to_metres);
    if (std::abs(kUnits[i].to_metres / info.units_to_metres - 1.0) < 1e-3) best = i;
  }
  units_->setCurrentIndex(best);
  units_->setAccessibleName(tr("Units"));
  rate_->setRange(1.0, 2000.0);
  rate_->setDecimals(2);
  rate_->setSuffix(tr(" frames/s"));
  rate_->setValue(info.frame_rate > 0 ? info.frame_rate : 120.0);
  rate_->setAccessibleName(tr("Frame rate"));

  auto said = [](bool stated) { return stated ? tr("stated in the file") : tr("guessed"); };
  found_->setWordWrap(true);
  found_->setText(tr("Format %1. Up axis %2 (%3); units %4 (%5); %6 frames/s (%7).")
                      .arg(QString::fromStdString(info.format),
                           QString::fromStdString(info.up_axis), said(info.up_axis_stated),
                           QString::fromStdString(info.units_label), said(info.units_stated))
                      .arg(info.frame_rate, 0, 'f', 2)
                      .arg(said(info.frame_rate_stated)));

  auto* form = new QFormLayout;
  form->addRow(tr("Up axis:"), up_axis_);
  form->addRow(tr("Units:"), units_);
  form->addRow(tr("Frame rate:"), rate_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  QPushButton* mapping = buttons->addButton(tr("Body mapping..."), QDialogButtonBox::ActionRole);
  mapping->setToolTip(tr("Say which markers are the hands, feet, waist, shoulders and head"));
  connect(mapping, &QPushButton::clicked, this, &MotionImportDialog::bodyMappingRequested);
  auto* side = new QVBoxLayout;
  side->addWidget(found_);
  side->addLayout(form);
  side->addStretch();
  auto* row = new QHBoxLayout;
  row->addLayout(side, 1);
  row->addWidget(preview_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(buttons);

  preview_->setClip(clip_);
  connect(up_axis_, &QComboBox::currentIndexChanged, this, &MotionImportDialog::updatePreview);
  connect(units_, &QComboBox::currentIndexChanged, this, &MotionImportDialog::updatePreview);
  updatePreview();
}

void MotionImportDialog::updatePreview() {
  const QString up = up_axis_->currentData().toString();
  const double scale = units_->currentData().toDouble() / info_.units_to_metres;
  preview_->setTransform(info_.up_axis.empty() ? 'z' : info_.up_axis[0],
                         up.isEmpty() ? 'z' : up.at(0).toLatin1(), scale);
}

MotionLoadOptions MotionImportDialog::options() const {
  MotionLoadOptions o;
  o.up_axis = up_axis_->currentData().toString().toStdString();
  o.units_to_metres = units_->currentData().toDouble();
  o.frame_rate = rate_->value();
  o.skeleton_path = info_.skeleton_path;
  return o;
}

}  // namespace kp::ui
