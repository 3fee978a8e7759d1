#pragma once
// The threshold panel: every parameter of parameter_specs(), grouped as the table
// groups them (beats, motion, hands, feet, CoM, rule), each with a slider and a spin box (or a
// check box for on/off switches), its unit, and a tooltip saying what it does; a preset chooser.
// Edits are throttled: the first at once, then the newest parameter set at most once per
// kThrottleMs, never a queue of stale ones (and the runner supersedes whatever is still running).
// Below the thresholds, both methods' results for them (TuningResultsView); beside the built-in
// presets, the user's own, saved by name (UserPresets). The chooser always tells the truth about
// the thresholds in use: the preset they equal, or "<preset> (modified)" once edited away from the
// last one chosen ("Custom" when none was, e.g. a session's own thresholds); choosing a preset
// again restores it.
#include <map>
#include <string>
#include <vector>

#include <QTimer>
#include <QWidget>

#include "analysis/analysis_result.h"
#include "analysis/parameters.h"
#include "tuning/user_presets.h"

class QComboBox;
class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSlider;

namespace kp::ui {

class TuningResultsView;

class ParameterPanel : public QWidget {
  Q_OBJECT
public:
  // `settings_file`: where user presets live (empty: the application's settings).
  explicit ParameterPanel(QWidget* parent = nullptr, QString settings_file = {});

  const Parameters& parameters() const { return parameters_; }
  QString preset() const { return base_preset_; }
  static constexpr int kThrottleMs = 30;
  TuningResultsView* results() const { return results_; }
  UserPresets& userPresets() { return user_presets_; }
  QComboBox* presetChooser() const { return presets_; }
  // A built-in preset's name ("default", "paper", "slow", "fast") and a spec's unit, as shown.
  static QString presetTitle(const std::string& name);
  static QString unitText(const std::string& unit);

public slots:
  // Shows these values and the preset chooser's key they came from ("" = none: "Custom" unless
  // they equal a preset), e.g. a session opened or an undo; emits nothing.
  void setParameters(const kp::Parameters& parameters, const QString& preset = {});
  // One value changed elsewhere (a threshold line dragged on the timeline), handled as an edit in
  // the panel: the controls show it and the throttled re-run follows. An unknown key is ignored.
  void editValue(const QString& key, double value);
  void applyPreset(const QString& name);  // a built-in one
  // Applies a user preset; false when there is none by that name.
  bool applyUserPreset(const QString& name);
  // Saves the thresholds in use under `name` and selects it.
  void saveUserPreset(const QString& name);
  void deleteUserPreset(const QString& name);
  // Reference key pose times (motion clock, s) to score against; empty: none.
  void setReference(std::vector<double> times_s);
  // A re-run finished: shows both methods' counts (and scores).
  void showResult(const kp::AnalysisResult& result);

signals:
  // The user changed the thresholds; `preset` is the chooser's key of the preset they came from.
  void parametersEdited(const kp::Parameters& parameters, const QString& preset);

protected:
  void changeEvent(QEvent* event) override;

private:
  struct Row {
    const ParameterSpec* spec = nullptr;
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
    QCheckBox* check = nullptr;
    QLabel* label = nullptr;
  };
  QWidget* makeRow(const ParameterSpec& spec);
  void edited(const std::string& key, double value);
  void showValues();
  static QString groupTitle(const std::string& group);
  void fillPresets();
  void showPresetState();  // selects the preset in use, or says the thresholds were modified
  QString presetName(const QString& data) const;
  void retranslate();
  void askPresetName();
  void updateDeleteButton();

  Parameters parameters_;
  std::map<std::string, Row> rows_;
  QComboBox* presets_ = nullptr;
  QPushButton* save_preset_ = nullptr;
  QPushButton* delete_preset_ = nullptr;
  QLabel* preset_label_ = nullptr;
  std::map<std::string, QGroupBox*> group_boxes_;
  QString base_preset_;  // combo data of the preset last chosen (or matched); empty: none
  std::vector<std::pair<QString, Parameters>> known_presets_;  // combo data -> its values
  TuningResultsView* results_ = nullptr;
  UserPresets user_presets_;
  QTimer throttle_;            // running: sent less than kThrottleMs ago
  bool edit_pending_ = false;  // an edit arrived since, to send when throttle_ ends
  bool showing_ = false;       // true while showValues() sets the controls
};

}  // namespace kp::ui
