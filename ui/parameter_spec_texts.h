#pragma once
// The labels and descriptions of the thresholds (kp::ParameterSpec in core/analysis/parameters.cpp)
// come from core, which has no Qt, so lupdate cannot see them there. They are marked for it here,
// under the context "kp::ParameterSpec" that the parameter panel translates them in;
// tests/ui/test_translations.cpp fails when a spec's text is missing from this list.
#include <QString>

#include <string>

namespace kp::ui {

// The text in the interface language; unchanged when the catalogue has no translation.
QString translated_parameter_text(const std::string& english);

}  // namespace kp::ui
