#pragma once
// Rendering a picture with Debian's gnuplot, all or nothing: the data, the script and the
// image are written under temporary names, gnuplot renders from those, and only when it
// succeeded are all three renamed to theirs. A failed run leaves none of them behind.

#include <memory>
#include <string>

#include "atomic_file_writer.hpp"
#include "plot_files.hpp"

namespace gaitcycle::cli {

/// The gnuplot executable on PATH; InvalidInput saying how to install it if there is none.
/// Called before any work is done.
std::string find_gnuplot();

/// What one picture is made of: the data it draws and the script that draws it. The
/// script reads the gnuplot variables `datafile` and `outfile`, defaulting to the final
/// names, so that the renderer can point it at the temporaries.
struct Picture {
  std::string data;
  std::string script;
};

/// A picture rendered into temporaries beside its three files, not yet in place: commit()
/// renames all three; destroyed without it, it removes them.
class DrawnPicture {
 public:
  DrawnPicture(const PictureFiles& files, const std::string& flag);
  void commit();

 private:
  friend DrawnPicture draw_picture(const std::string&, const PictureFiles&, const Picture&,
                                   const std::string&);
  std::unique_ptr<AtomicFileWriter> data_, script_, image_;
};

/// Renders `picture` into temporaries (the rules of render_picture), leaving them there.
DrawnPicture draw_picture(const std::string& gnuplot, const PictureFiles& files, const Picture& picture,
                          const std::string& flag = "--out");

/// Writes and renders `picture` into `files`. gnuplot runs in files.directory with its
/// output captured: on success it must print nothing (an animation's frame count aside);
/// anything else it says, or a failure, is thrown (std::runtime_error, quoting gnuplot) after
/// the temporaries are removed. An unwritable folder is InvalidInput naming `flag`.
void render_picture(const std::string& gnuplot, const PictureFiles& files, const Picture& picture,
                    const std::string& flag = "--out");

}  // namespace gaitcycle::cli
