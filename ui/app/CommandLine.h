#pragma once
// The window's command line: the same window runs interactively or, with
// `-platform offscreen` and a script of options, without a display (CI, scripted sessions):
//
//   houghfusion -platform offscreen --open synth:tiny --boxes boxes.json --play 20
//               --write-training-data out/ --screenshot shot.png --dock model
//   houghfusion -platform offscreen --detect-forest trees/ --detect-source synth:tiny --detect 10
//               --screenshot detect.png --dock hough

#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>

namespace hf::ui {

struct CommandLineOptions {
  QString open;                      ///< source to open
  QString project;                   ///< annotation project to open
  QString boxes;                     ///< boxes.json holding from frame 0
  std::optional<std::int64_t> play;  ///< frames to play, then stop (scripted default: all when writing, else 1)
  QString writeTrainingData;         ///< dataset folder the played frames are written to
  QString screenshot;                ///< PNG to write when done
  QString dock;                      ///< the dock to grab ("all": one PNG per dock); empty: the window
  QString device;                    ///< compute device; empty: the setting
  int select = 0;                    ///< box selected for the screenshots (its gizmo and side panel); 0: none
  QString modelView;                 ///< the model view's camera for the screenshots: follow, fit, top, front, side
  bool groundTruthPoses = false;
  int presetFrames = 0;                   ///< synthetic presets: frames per sequence (0: the preset's)
  int presetWidth = 0, presetHeight = 0;  ///< synthetic presets: image size (0: the preset's)
  QString mode;                           ///< the mode shown: annotate, train, detect, evaluate; empty: annotate
  // Detect mode (a scripted detection instead of the annotation script).
  QString detectForest;                       ///< forest folder for Detect
  QString detectSource;                       ///< source to detect in; empty: --open
  std::optional<std::int64_t> detectFrames;   ///< frames to detect in, then stop
  std::optional<float> detectThreshold;       ///< normalised vote mass in [0, 1]
  std::optional<int> detectDepth, detectStride;
  QString detectBoxes;                        ///< dataset whose annotations give the class box sizes
  bool detectVerbose = false;                 ///< print Appendix C's verbose readout per frame
  bool hough3d = false;                       ///< the Hough dock shows its 3D tab (where OpenGL exists)

  /// True when the options run a detection script.
  bool detecting() const { return detectFrames.has_value(); }
  /// True when the options make a script that runs and exits.
  bool scripted() const {
    return !screenshot.isEmpty() || play.has_value() || !writeTrainingData.isEmpty() || detecting();
  }
};

/// Declares the options on `parser` (with --help and --version).
void addCommandLineOptions(QCommandLineParser& parser);
/// Reads the options from a parser that has parsed; an error message on a bad value.
std::optional<QString> readCommandLineOptions(const QCommandLineParser& parser, CommandLineOptions& options);
/// "houghfusion 0.1.0 (Qt 6.4.2; CUDA no; OpenNI2 yes)".
QString versionLine();

}  // namespace hf::ui
