#pragma once
// Threshold presets the user saved by name, beside the built-in ones of
// Parameters::preset(). Kept in QSettings as one map name -> the Parameters' JSON, so any name
// (slashes included) is a valid key and the set is read and written whole.
#include <optional>

#include <QString>
#include <QStringList>

#include "analysis/parameters.h"

namespace kp::ui {

class UserPresets {
public:
  // Empty `settings_file`: the application's settings; otherwise that INI file (tests).
  explicit UserPresets(QString settings_file = {});

  QStringList names() const;  // sorted
  // Null when there is no such preset or what is stored is not a valid parameter set.
  std::optional<Parameters> load(const QString& name) const;
  void save(const QString& name, const Parameters& parameters);  // replaces a same-named one
  void remove(const QString& name);

private:
  QString settings_file_;
};

}  // namespace kp::ui
