#include "tuning/parameter_panel.h"

#include "tuning/tuning_results_view.h"

#include <cmath>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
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
const QString kModified = QStringLiteral("modified:");  // the entry saying "edited since"

int slider_of(const ParameterSpec& s, double v) {
  return int(std::lround((v - s.min) / (s.max - s.min) * kSliderSteps));
}
double value_of(const ParameterSpec& s, int position) {
  const double v = s.min + (s.max - s.min) * position / kSliderSteps;
  return s.step > 0 ? s.min + std::round((v - s.min) / s.step) * s.step : v;
}
int decimals_of(double step) {
  int d = 0;
  while (d < 4 && std::abs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-9)
    ++d;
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
  if (group == "structure") return tr("Structure (movement classes)");
  return QString::fromStdString(group);
}

QString ParameterPanel::presetTitle(const std::string& name) {
  if (name == "default") return tr("Default");
  if (name == "paper") return tr("Paper's rules");
  if (name == "slow") return tr("Slow dance");
  if (name == "fast") return tr("Fast dance");
  if (name == "continuous") return tr("Rarely stopping dance");
  return QString::fromStdString(name);
}

QString ParameterPanel::unitText(const std::string& unit) {
  if (unit == "BPM") return tr("BPM", "unit: beats per minute");
  if (unit == "Hz") return tr("Hz", "unit: hertz");
  if (unit == "s") return tr("s", "unit: seconds");
  if (unit == "m") return tr("m", "unit: metres");
  if (unit == "m/s") return tr("m/s", "unit: metres per second");
  if (unit == "%") return tr("%", "unit: percent");
  if (unit == "count") return tr("limbs", "unit of a count of limbs");
  if (unit == "×t_rhythm") return tr("× beat period", "unit: times the beat period");
  if (unit == "×reference") return tr("× reference", "unit: times the part's reference speed");
  if (unit == "ratio") return tr("×", "unit: a ratio of two quantities");
  if (unit == "on/off") return {};
  return QString::fromStdString(unit);
}

ParameterPanel::ParameterPanel(QWidget* parent, QString settings_file)
    : QWidget(parent), user_presets_(std::move(settings_file)) {
  setAccessibleName(tr("Thresholds"));
  throttle_.setSingleShot(true);
  throttle_.setInterval(kThrottleMs);
  connect(&throttle_, &QTimer::timeout, this, [this] {
    if (!edit_pending_) return;  // the quiet end of a burst
    edit_pending_ = false;
    emit parametersEdited(parameters_, base_preset_);
    throttle_.start();
  });

  auto* outer = new QVBoxLayout(this);
  auto* preset_row = new QHBoxLayout;
  presets_ = new QComboBox(this);
  base_preset_ = kBuiltIn + QStringLiteral("default");
  connect(presets_, &QComboBox::activated, this, [this](int i) {
    const QString data = presets_->itemData(i).toString();
    if (data.startsWith(kUser))
      applyUserPreset(data.mid(kUser.size()));
    else if (data.startsWith(kBuiltIn))
      applyPreset(data.mid(kBuiltIn.size()));
    // the "(modified)" entry is the thresholds in use: nothing to apply
  });
  connect(presets_, &QComboBox::currentIndexChanged, this, [this] { updateDeleteButton(); });
  preset_label_ = new QLabel(this);
  preset_label_->setBuddy(presets_);
  save_preset_ = new QPushButton(this);
  connect(save_preset_, &QPushButton::clicked, this, &ParameterPanel::askPresetName);
  delete_preset_ = new QPushButton(this);
  connect(delete_preset_, &QPushButton::clicked, this, [this] {
    const QString data = presets_->currentData().toString();
    if (data.startsWith(kUser)) deleteUserPreset(data.mid(kUser.size()));
  });
  preset_row->addWidget(preset_label_);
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
      auto* box = new QGroupBox(inner);
      group_boxes_[spec.group] = box;
      form = new QFormLayout(box);
      groups->addWidget(box);
    }
    auto* label = new QLabel(inner);
    QWidget* row = makeRow(spec);
    rows_[spec.key].label = label;
    label->setBuddy(row);
    form->addRow(label, row);
  }
  groups->addStretch();
  scroll->setWidget(inner);
  outer->addWidget(scroll, 1);
  results_ = new TuningResultsView(this);
  outer->addWidget(results_);
  retranslate();
  showValues();
}

void ParameterPanel::retranslate() {
  setAccessibleName(tr("Thresholds"));
  presets_->setAccessibleName(tr("Preset"));
  presets_->setToolTip(tr("Replace every threshold with a preset"));
  preset_label_->setText(tr("Preset:"));
  save_preset_->setText(tr("Save..."));
  save_preset_->setAccessibleName(tr("Save preset"));
  save_preset_->setToolTip(tr("Save the thresholds in use as a preset of your own"));
  delete_preset_->setText(tr("Delete"));
  delete_preset_->setAccessibleName(tr("Delete preset"));
  delete_preset_->setToolTip(tr("Delete the selected preset of your own"));
  for (auto& [group, box] : group_boxes_) box->setTitle(groupTitle(group));
  for (auto& [key, row] : rows_) {
    const ParameterSpec& spec = *row.spec;
    const QString name = QCoreApplication::translate("kp::ParameterSpec", spec.label.c_str());
    const QString tip = QCoreApplication::translate("kp::ParameterSpec", spec.description.c_str());
    row.label->setText(name);
    row.label->setToolTip(tip);
    QWidget* control = row.check ? static_cast<QWidget*>(row.check) : row.slider->parentWidget();
    control->setToolTip(tip);
    if (row.check) {
      row.check->setAccessibleName(name);
      continue;
    }
    row.slider->setAccessibleName(name);
    row.spin->setAccessibleName(name);
    const QString unit = unitText(spec.unit);
    row.spin->setSuffix(unit.isEmpty() ? QString() : QStringLiteral(" ") + unit);
  }
  fillPresets();
}

void ParameterPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && preset_label_) retranslate();
  QWidget::changeEvent(event);
}

void ParameterPanel::fillPresets() {
  {
    const QSignalBlocker b(presets_);
    presets_->clear();
    known_presets_.clear();
    for (const std::string& name : Parameters::preset_names()) {
      const QString data = kBuiltIn + QString::fromStdString(name);
      presets_->addItem(presetTitle(name), data);
      known_presets_.emplace_back(data, Parameters::preset(name));
    }
    for (const QString& name : user_presets_.names()) {
      //: A preset the user saved, by the name they gave it.
      presets_->addItem(tr("%1 (yours)").arg(name), kUser + name);
      if (const std::optional<Parameters> p = user_presets_.load(name))
        known_presets_.emplace_back(kUser + name, *p);
    }
  }
  showPresetState();
}

QString ParameterPanel::presetName(const QString& data) const {
  if (data.startsWith(kBuiltIn)) return presetTitle(data.mid(kBuiltIn.size()).toStdString());
  if (data.startsWith(kUser)) return data.mid(kUser.size());
  return {};
}

void ParameterPanel::showPresetState() {
  const auto equals_in_use = [this](const QString& data) {
    for (const auto& [d, p] : known_presets_)
      if (d == data) return p == parameters_;
    return false;
  };
  // The preset last chosen first, so that of two equal presets the chosen one stays shown.
  QString match = equals_in_use(base_preset_) ? base_preset_ : QString();
  for (std::size_t i = 0; match.isEmpty() && i < known_presets_.size(); ++i)
    if (known_presets_[i].second == parameters_) match = known_presets_[i].first;

  const QSignalBlocker b(presets_);
  int modified = presets_->findData(kModified);
  if (!match.isEmpty()) {
    base_preset_ = match;
    if (modified >= 0) presets_->removeItem(modified);
    presets_->setCurrentIndex(presets_->findData(match));
  } else {
    const bool known = presets_->findData(base_preset_) >= 0;
    //: The preset chooser once a threshold was changed away from the preset chosen.
    const QString text = known ? tr("%1 (modified)").arg(presetName(base_preset_))
                               //: Thresholds that are no preset (e.g. a session's own).
                               : tr("Custom");
    if (modified < 0) {
      presets_->addItem(text, kModified);
      modified = presets_->count() - 1;
    }
    presets_->setItemText(modified, text);
    presets_->setCurrentIndex(modified);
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
  base_preset_ = kUser + name;
  fillPresets();
}

void ParameterPanel::deleteUserPreset(const QString& name) {
  user_presets_.remove(name);
  fillPresets();
}

bool ParameterPanel::applyUserPreset(const QString& name) {
  const std::optional<Parameters> p = user_presets_.load(name);
  if (!p) return false;
  parameters_ = *p;
  base_preset_ = kUser + name;
  showValues();
  showPresetState();
  throttle_.stop();
  edit_pending_ = false;
  emit parametersEdited(parameters_, base_preset_);
  return true;
}

void ParameterPanel::setReference(std::vector<double> times_s) {
  results_->setReference(std::move(times_s));
}

void ParameterPanel::showResult(const AnalysisResult& result) {
  results_->showResult(result);
}

QWidget* ParameterPanel::makeRow(const ParameterSpec& spec) {
  Row row;
  row.spec = &spec;
  if (spec.unit == "on/off") {
    row.check = new QCheckBox(this);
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
  row.spin = new QDoubleSpinBox(box);
  row.spin->setRange(spec.min, spec.max);
  row.spin->setSingleStep(spec.step);
  row.spin->setDecimals(decimals_of(spec.step));
  row.spin->setKeyboardTracking(false);
  layout->addWidget(row.slider, 1);
  layout->addWidget(row.spin);
  connect(row.slider, &QSlider::valueChanged, this,
          [this, s = &spec](int position) { edited(s->key, value_of(*s, position)); });
  connect(row.spin, &QDoubleSpinBox::valueChanged, this,
          [this, key = spec.key](double v) { edited(key, v); });
  rows_[spec.key] = row;
  return box;
}

void ParameterPanel::edited(const std::string& key, double value) {
  if (showing_) return;
  parameters_.set(key, value);
  showValues();  // the other control of the row follows
  showPresetState();
  // Leading edge at once (a single change is shown without waiting), then at most one send per
  // kThrottleMs with the newest values: a drag's stream of edits never queues up.
  if (throttle_.isActive()) {
    edit_pending_ = true;
    return;
  }
  emit parametersEdited(parameters_, base_preset_);
  throttle_.start();
}

void ParameterPanel::editValue(const QString& key, double value) {
  if (find_parameter_spec(key.toStdString()) && std::isfinite(value))
    edited(key.toStdString(), value);
}

void ParameterPanel::setParameters(const Parameters& parameters, const QString& preset) {
  // The session's own values, once the panel's throttled edit is out: showing them must not
  // send an older edit afterwards.
  if (parameters == parameters_ && preset == base_preset_) return;
  parameters_ = parameters;
  base_preset_ = preset;
  showValues();
  showPresetState();
}

void ParameterPanel::applyPreset(const QString& name) {
  parameters_ = Parameters::preset(name.toStdString());
  base_preset_ = kBuiltIn + name;
  showValues();
  showPresetState();
  throttle_.stop();
  edit_pending_ = false;
  emit parametersEdited(parameters_, base_preset_);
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
