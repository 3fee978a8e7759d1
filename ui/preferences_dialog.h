#pragma once
// Edit > Preferences: the interface language (switched at once, without a restart: the Language
// installs the new catalogue and every widget retranslates on the LanguageChange Qt sends) and
// the size of the interface text. Changes apply as soon as they are made, and are remembered
// for the next run when the dialog is given InterfacePreferences.
#include <QDialog>
#include <QFont>
#include <QString>

class QComboBox;
class QLabel;
class QSpinBox;

namespace kp::ui {

class InterfacePreferences;
class Language;

// The interface font: the platform's general font scaled by percent (clamped to 50..300), with
// a Japanese font as fallback for kana and kanji when the language is Japanese (otherwise
// fontconfig may draw kanji with a Chinese font's glyph shapes).
QFont interface_font(int percent, const QString& language);
// Sets it as the application font; every widget without a font of its own follows.
void apply_interface_font(int percent, const QString& language);
// The scale of the current application font against the platform's general font, in percent.
int interface_font_percent();

class PreferencesDialog : public QDialog {
  Q_OBJECT
public:
  // remember: where the choices are kept for the next run (null: this run only).
  PreferencesDialog(Language& language, QWidget* parent = nullptr,
                    InterfacePreferences* remember = nullptr);

  QComboBox* language_box() const { return language_box_; }
  QSpinBox* font_scale_box() const { return font_scale_; }

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  void choose_language(int index);
  void choose_font_scale(int percent);

  Language& language_;
  InterfacePreferences* remember_;
  QLabel* language_label_ = nullptr;
  QComboBox* language_box_ = nullptr;
  QLabel* font_label_ = nullptr;
  QSpinBox* font_scale_ = nullptr;
};

}  // namespace kp::ui
