#pragma once
// Tests on the real capture and audio files of ../shared/data (KP_SHARED_DATA_DIR, set by
// CMakeLists.txt): a clone standing on its own skips them with a message naming the folder,
// and ctest counts them as skipped; CI has the folder and runs them all.
#include <filesystem>

#include <gtest/gtest.h>

#define KP_REQUIRE_SHARED_DATA()                                \
  if (!std::filesystem::is_directory(KP_SHARED_DATA_DIR))       \
  GTEST_SKIP() << "needs the real files of " KP_SHARED_DATA_DIR \
                  ", which is "                                 \
                  "not there (see ../shared/data/README.md)"
