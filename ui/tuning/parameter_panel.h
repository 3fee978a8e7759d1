#pragma once
// The threshold panel (issue 9): every parameter of parameter_specs(), grouped as the table
// groups them (beats, motion, hands, feet, CoM, rule), each with a slider and a spin box (or a
// check box for on/off switches), its unit, and a tooltip saying what it does; a preset chooser.
// Edits are throttled: the newest parameter set is sent at most once per kThrottleMs, never a
// queue of stale ones (and the runner supersedes whatever is still running).
#include <map>
#include <string>

#include <QTimer>
#include <QWidget>

#include "analysis/parameters.h"

class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QSlider;

namespace kp::ui {

class ParameterPanel : public QWidget {
  Q_OBJECT
public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  const Parameters& parameters() const { return parameters_; }
  static constexpr int kThrottleMs = 30;

public slots:
  // Shows these values (a session opened); emits nothing.
  void setParameters(const Parameters& parameters);
  void applyPreset(const QString& name);

signals:
  void parametersEdited(const kp::Parameters& parameters);

private:
  struct Row {
    const ParameterSpec* spec = nullptr;
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
    QCheckBox* check = nullptr;
  };
  QWidget* makeRow(const ParameterSpec& spec);
  void edited(const std::string& key, double value);
  void showValues();
  static QString groupTitle(const std::string& group);

  Parameters parameters_;
  std::map<std::string, Row> rows_;
  QComboBox* presets_ = nullptr;
  QTimer throttle_;
  bool showing_ = false;  // true while showValues() sets the controls
};

}  // namespace kp::ui
