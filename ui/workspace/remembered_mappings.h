#pragma once
// Body mappings remembered per marker set (docs/body-mapping.md): the key is the set of labels
// without subject prefixes (marker_set_key), so another take of the same set, or the same set on
// another subject, opens mapped. Kept in QSettings as one map key -> the mapping's JSON; the
// subject is not part of what is remembered (the new file's subject with those labels is used).
#include <optional>

#include <QString>

#include "motion/body_mapping.h"
#include "motion/motion_clip.h"

namespace kp::ui {

class RememberedMappings {
public:
  // Empty `settings_file`: the application's settings; otherwise that INI file (tests).
  explicit RememberedMappings(QString settings_file = {});

  // The mapping remembered for the clip's marker set, for the clip's subject that has those
  // labels; none when never remembered (or what is stored is no longer valid).
  std::optional<BodyMapping> find(const MotionClip& clip) const;
  void remember(const MotionClip& clip, const BodyMapping& mapping);

private:
  QString settings_file_;
};

}  // namespace kp::ui
