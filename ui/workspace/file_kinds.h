#pragma once
// Which kind of file a path is, by its extension: music, motion capture or a session. Used by
// drag and drop and by the open dialogs' filters.
#include <QString>
#include <QStringList>

namespace kp::ui {

enum class FileKind { Unknown, Music, Motion, Session };

FileKind file_kind(const QString& path);
QStringList music_patterns();   // "*.wav", ...
QStringList motion_patterns();  // from the motion readers

}  // namespace kp::ui
