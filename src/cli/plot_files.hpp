#pragma once
// Where a picture goes. `--out DIR/NAME.EXT` is the image; beside it go NAME.dat (the data
// it drew) and NAME.gp (the gnuplot script), so that `gnuplot NAME.gp` run in DIR redraws
// DIR/NAME.EXT from DIR/NAME.dat. The image format follows EXT.

#include <string>

namespace gaitcycle::cli {

enum class ImageFormat { kPng, kSvg, kPdf, kGif };

struct PictureFiles {
  std::string directory;  ///< the folder of all three ("." for none given)
  std::string image;      ///< NAME.EXT, relative to `directory`
  std::string data;       ///< NAME.dat
  std::string script;     ///< NAME.gp
  ImageFormat format = ImageFormat::kPng;

  /// `name` inside `directory`, for opening it from the current folder.
  std::string path(const std::string& name) const;
};

/// The files of `--out` for a picture of `kind`: .png, .svg or .pdf, and .gif for `walk`
/// (an animation) only. Anything else is InvalidInput naming the flag, the path and what
/// is accepted; so is a file name that is not printable UTF-8 (it is written into the
/// script). Checked before any work is done.
PictureFiles picture_files(const std::string& out, const std::string& kind,
                           const std::string& flag = "--out");

/// Checks, before any drawing, that the image, data and script paths can each be written
/// (output_path.hpp's rules): a folder or a device in their place is InvalidInput naming
/// `flag` and the path.
void check_picture_targets(const PictureFiles& files, const std::string& flag = "--out");

/// The gnuplot `set terminal` line for the format at a size given in pixels (PDF: at 100
/// pixels per inch); fonts are DejaVu Sans (the cairo and libgd terminals both find it).
std::string terminal_command(ImageFormat format, int width_px, int height_px);

}  // namespace gaitcycle::cli
