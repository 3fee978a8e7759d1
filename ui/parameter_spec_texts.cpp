#include "parameter_spec_texts.h"

#include <QCoreApplication>

namespace kp::ui {
namespace {

// Kept in step with core/analysis/parameters.cpp (label, then description, for each spec).
[[maybe_unused]] const char* const kMarkedForTranslation[] = {
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Slowest tempo"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Slowest tempo the beat tracker considers, for music and for a rhythm read "
                      "from the motion."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Fastest tempo"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Fastest tempo the beat tracker considers."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Low-pass cut-off"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Zero-phase Butterworth cut-off applied to every point before speeds are taken."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Longest gap filled"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Marker gaps up to this long are interpolated; longer ones give no candidates."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Reference speed percentile"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Each part's thresholds are fractions of this percentile of its own speed, "
                      "so slow and fast dances need no tuning."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Beat window"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "A part supports a beat when its stop lies within ± this fraction of the "
                      "(local) beat period of it."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Limbs needed"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "How many of {left hand, right hand, feet} must stop at a beat (with the "
                      "CoM) for a key pose."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Arrival window"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Default variant: a limb must have come to rest within this many beat periods before the "
        "beat, so a pose held over several beats is one key pose, not one per beat."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Hands: still spans"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Default variant: a hand supports a beat when it is still anywhere in the window (the flat "
        "bottom of a minimum-jerk stop), not only when its arg-min falls there."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "CoM and feet: stillness"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Default variant: the CoM and the feet support a beat when they are still in its window, "
        "however long they have been still (long stillness while only the arms dance)."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Local beat period"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Default variant: each beat's window follows the local beat period (tempo drift)."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Require an arrival"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Default variant: some limb must come to rest for the beat (within the "
                      "arrival window), so a held pose is one key pose."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Half-tempo guard"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "Default variant: when the dancer stops halfway between the beats about as often as on "
        "them, the beat tracker has halved the tempo and the grid is doubled."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Body slows on the beat"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "For dances that rarely stop: a key pose also where the whole body slows "
                      "down on a beat without coming to rest (a boundary between two movements)."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Slowing depth"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "With the rule above: the body's lowest speed in the beat's window must be "
                      "at most this percentage of its highest speed within a beat before and "
                      "after."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Hand stop speed"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "A hand is stopped while slower than this fraction of its reference speed."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Hand peak speed"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Paper rules: two hand minima are separate stops only if the hand moves "
                      "faster than this fraction between them."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Hand noise floor"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "The hand stop speed is never below this, so marker noise alone is not motion."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "CoM stop speed"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "The centre of mass is stopped while slower than this fraction of its reference speed."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "CoM peak speed"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Paper rules: two CoM minima are separate stops only if the CoM moves faster "
                      "than this fraction between them."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "CoM noise floor"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "The CoM stop speed is never below this (a still body's CoM still jitters)."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Foot moving speed"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "A foot is moving while faster than this fraction of its reference speed."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Foot noise floor"),
    QT_TRANSLATE_NOOP(
        "kp::ParameterSpec",
        "The foot moving speed is never below this, so a planted foot's jitter is not a step."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Shortest step"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "A foot movement counts only if the foot travels farther than this."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Same movement within"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Two primitives are the same movement when their hand, foot, waist and "
                      "CoM-height paths differ by at most this (RMS over limbs, at the same "
                      "fractions of their duration)."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Longest duration ratio"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "Primitives whose lengths in beats differ by more than this factor are never "
                      "the same movement."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Mirrored repeats"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "A movement danced with left and right swapped joins the class it mirrors "
                      "(written A')."),
    QT_TRANSLATE_NOOP("kp::ParameterSpec", "Mirror evidence"),
    QT_TRANSLATE_NOOP("kp::ParameterSpec",
                      "A repeat counts as mirrored when its mirror image is closer than this "
                      "fraction of its distance as danced (symmetric movements stay unmirrored)."),
};

}  // namespace

QString translated_parameter_text(const std::string& english) {
  return QCoreApplication::translate("kp::ParameterSpec", english.c_str());
}

}  // namespace kp::ui
