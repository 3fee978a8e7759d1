#include "tuning/parameter_panel.h"

#include "tuning/tuning_results_view.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

namespace kp::ui {

namespace {
constexpr int kSliderSteps = 1000;
// Combo item data: which kind of preset an entry is, then its name.
const QString kBuiltIn = QStringLiteral("builtin:");
const QString kUser = QStringLiteral("user:");

int slider_of(const ParameterSpec& s, double v) {
  return int(std::lround((v - s.min) / (s.max - s.min) * kSliderSteps));
}
double value_of(const ParameterSpec& s, int position) {
  const double v = s.min + (s.max - s.min) * position / kSliderSteps;
  return s.step > 0 ? s.min + std::round((v - s.min) / s.step) * s.step : v;
}
int decimals_of(double step) {
  int d = 0;
  while (d < 4 && std::abs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-9) ++d;
  return d;
}
}  // namespace

QString ParameterPanel::groupTitle(const std::string& group) {
  if (group == "beats") return tr("Beats");
  if (group == "motion") return tr("Motion");
  if (group == "hands") return tr("Hands (L red, R green)");
  if (group == "feet") return tr("Feet");
  if (group == "com") return tr("Centre of mass");
  if (group == "rule") return tr("Key pose rule");
  return QString::fromStdString(group);
}

ParameterPanel::ParameterPanel(QWidget* parent, QString settings_file)
    : QWidget(parent), user_presets_(std::move(settings_file)) {
  setAccessibleName(tr("Thresholds"));
  throttle_.setSingleShot(true);
  throttle_.setInterval(kThrottleMs);
  connect(&throttle_, &QTimer::timeout, this, [this] { emit parametersEdited(parameters_); });

  auto* outer = new QVBoxLayout(this);
  auto* preset_row = new QHBoxLayout;
  presets_ = new QComboBox(this);
  presets_->setAccessibleName(tr("Preset"));
  presets_->setToolTip(tr("Replace every threshold with a preset"));
  fillPresets();
  connect(presets_, &QComboBox::activated, this, [this](int i) {
    const QString data = presets_->itemData(i).toString();
    if (data.startsWith(kUser))
      applyUserPreset(data.mid(kUser.size()));
    else
      applyPreset(data.mid(kBuiltIn.size()));
  });
  connect(presets_, &QComboBox::currentIndexChanged, this, [this] { updateDeleteButton(); });
  auto* preset_label = new QLabel(tr("Preset:"), this);
  preset_label->setBuddy(presets_);
  save_preset_ = new QPushButton(tr("Save..."), this);
  save_preset_->setAccessibleName(tr("Save preset"));
  save_preset_->setToolTip(tr("Save the thresholds in use as a preset of your own"));
  connect(save_preset_, &QPushButton::clicked, this, &ParameterPanel::askPresetName);
  delete_preset_ = new QPushButton(tr("Delete"), this);
  delete_preset_->setAccessibleName(tr("Delete preset"));
  delete_preset_->setToolTip(tr("Delete the selected preset of your own"));
  connect(delete_preset_, &QPushButton::clicked, this, [this] {
    const QString data = presets_->currentData().toString();
    if (data.startsWith(kUser)) deleteUserPreset(data.mid(kUser.size()));
  });
  preset_row->addWidget(preset_label);
  preset_row->addWidget(presets_, 1);
  preset_row->addWidget(save_preset_);
  preset_row->addWidget(delete_preset_);
  outer->addLayout(preset_row);
  updateDeleteButton();

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* inner = new QWidget(scroll);
  auto* groups = new QVBoxLayout(inner);
  std::map<std::string, QFormLayout*> forms;
  for (const ParameterSpec& spec : parameter_specs()) {
    QFormLayout*& form = forms[spec.group];
    if (!form) {
      auto* box = new QGroupBox(groupTitle(spec.group), inner);
      form = new QFormLayout(box);
      groups->addWidget(box);
    }
    auto* label = new QLabel(QCoreApplication::translate("kp::ParameterSpec", spec.label.c_str()), inner);
    const QString tip = QCoreApplication::translate("kp::ParameterSpec", spec.description.c_str());
    label->setToolTip(tip);
    QWidget* row = makeRow(spec);
    row->setToolTip(tip);
    label->setBuddy(row);
    form->addRow(label, row);
  }
  groups->addStretch();
  scroll->setWidget(inner);
  outer->addWidget(scroll, 1);
  results_ = new TuningResultsView(this);
  outer->addWidget(results_);
  showValues();
}

void ParameterPanel::fillPresets(const QString& select_user) {
  const QSignalBlocker b(presets_);
  presets_->clear();
  for (const std::string& name : Parameters::preset_names())
    presets_->addItem(QString::fromStdString(name), kBuiltIn + QString::fromStdString(name));
  for (const QString& name : user_presets_.names()) {
    presets_->addItem(tr("%1 (yours)").arg(name), kUser + name);
    if (name == select_user) presets_->setCurrentIndex(presets_->count() - 1);
  }
  if (delete_preset_) updateDeleteButton();
}

void ParameterPanel::updateDeleteButton() {
  delete_preset_->setEnabled(presets_->currentData().toString().startsWith(kUser));
}

void ParameterPanel::askPresetName() {
  bool ok = false;
  const QString name = QInputDialog::getText(this, tr("Save preset"), tr("Preset name:"),
                                             QLineEdit::Normal, QString(), &ok)
                           .trimmed();
  if (ok && !name.isEmpty()) saveUserPreset(name);
}

void ParameterPanel::saveUserPreset(const QString& name) {
  user_presets_.save(name, parameters_);
  fillPresets(name);
}

void ParameterPanel::deleteUserPreset(const QString& name) {
  user_presets_.remove(name);
  fillPresets();
}

bool ParameterPanel::applyUserPreset(const QString& name) {
  const std::optional<Parameters> p = user_presets_.load(name);
  if (!p) return false;
  parameters_ = *p;
  showValues();
  throttle_.stop();
  emit parametersEdited(parameters_);
  return true;
}

void ParameterPanel::setReference(std::vector<double> times_s) {
  results_->setReference(std::move(times_s));
}

void ParameterPanel::showResult(const AnalysisResult& result) { results_->showResult(result); }

QWidget* ParameterPanel::makeRow(const ParameterSpec& spec) {
  Row row;
  row.spec = &spec;
  const QString name = QCoreApplication::translate("kp::ParameterSpec", spec.label.c_str());
  if (spec.unit == "on/off") {
    row.check = new QCheckBox(this);
    row.check->setAccessibleName(name);
    connect(row.check, &QCheckBox::toggled, this,
            [this, key = spec.key](bool on) { edited(key, on ? 1.0 : 0.0); });
    rows_[spec.key] = row;
    return row.check;
  }
  auto* box = new QWidget(this);
  auto* layout = new QHBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  row.slider = new QSlider(Qt::Horizontal, box);
  row.slider->setRange(0, kSliderSteps);
  row.slider->setAccessibleName(name);
  row.spin = new QDoubleSpinBox(box);
  row.spin->setRange(spec.min, spec.max);
  row.spin->setSingleStep(spec.step);
  row.spin->setDecimals(decimals_of(spec.step));
  row.spin->setSuffix(QStringLiteral(" ") + QString::fromStdString(spec.unit));
  row.spin->setAccessibleName(name);
  row.spin->setKeyboardTracking(false);
  layout->addWidget(row.slider, 1);
  layout->addWidget(row.spin);
  connect(row.slider, &QSlider::valueChanged, this, [this, s = &spec](int position) {
    edited(s->key, value_of(*s, position));
  });
  connect(row.spin, &QDoubleSpinBox::valueChanged, this,
          [this, key = spec.key](double v) { edited(key, v); });
  rows_[spec.key] = row;
  return box;
}

void ParameterPanel::edited(const std::string& key, double value) {
  if (showing_) return;
  parameters_.set(key, value);
  showValues();  // the other control of the row follows
  if (!throttle_.isActive()) throttle_.start();
}

void ParameterPanel::editValue(const QString& key, double value) {
  if (find_parameter_spec(key.toStdString()) && std::isfinite(value)) edited(key.toStdString(), value);
}

void ParameterPanel::setParameters(const Parameters& parameters) {
  parameters_ = parameters;
  showValues();
}

void ParameterPanel::applyPreset(const QString& name) {
  parameters_ = Parameters::preset(name.toStdString());
  showValues();
  throttle_.stop();
  emit parametersEdited(parameters_);
}

void ParameterPanel::showValues() {
  showing_ = true;
  for (auto& [key, row] : rows_) {
    const double v = parameters_.get(key);
    if (row.check) {
      const QSignalBlocker b(row.check);
      row.check->setChecked(v >= 0.5);
      continue;
    }
    const QSignalBlocker b1(row.slider), b2(row.spin);
    row.slider->setValue(slider_of(*row.spec, v));
    row.spin->setValue(v);
  }
  showing_ = false;
}

}  // namespace kp::ui
