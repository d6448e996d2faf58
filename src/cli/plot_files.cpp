#include "plot_files.hpp"

#include <cctype>
#include <cstdio>

#include "gaitcycle/errors.hpp"
#include "echo.hpp"
#include "output_path.hpp"
#include "plot_text.hpp"

namespace gaitcycle::cli {

std::string PictureFiles::path(const std::string& name) const {
  if (directory == ".") return name;
  return directory.back() == '/' ? directory + name : directory + "/" + name;
}

PictureFiles picture_files(const std::string& out, const std::string& kind, const std::string& flag) {
  const auto slash = out.find_last_of('/');
  const std::string name = slash == std::string::npos ? out : out.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  std::string ext = dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool walk = kind == "walk";
  const std::string accepted =
      walk ? "accepted: .gif (the animation), .png, .svg or .pdf (a strip of poses)"
           : "accepted: .png, .svg, .pdf (.gif is for plot walk)";
  const auto bad = [&](const std::string& what) {
    return InvalidInput(flag + " = " + echo_text(out) + ": " + what + " (" + accepted + ")");
  };
  PictureFiles files;
  if (ext == ".png")
    files.format = ImageFormat::kPng;
  else if (ext == ".svg")
    files.format = ImageFormat::kSvg;
  else if (ext == ".pdf")
    files.format = ImageFormat::kPdf;
  else if (ext == ".gif" && walk)
    files.format = ImageFormat::kGif;
  else
    throw bad(ext.empty() ? std::string("no extension") : "extension " + echo_text(ext));
  if (!is_printable_utf8(name))
    throw InvalidInput(flag + " = " + echo_text(out) + ": the file name has a control character or " +
                       "bytes that are not UTF-8; a picture's name is written into its gnuplot " +
                       "script, so it must be printable UTF-8");
  const std::string stem = name.substr(0, dot);
  files.directory = slash == std::string::npos ? "." : (slash == 0 ? "/" : out.substr(0, slash));
  files.image = name;
  files.data = stem + ".dat";
  files.script = stem + ".gp";
  return files;
}

void check_picture_targets(const PictureFiles& files, const std::string& flag) {
  for (const std::string* name : {&files.image, &files.data, &files.script})
    check_output_target(files.path(*name), flag);
}

std::string terminal_command(ImageFormat format, int width_px, int height_px) {
  char size[64];
  switch (format) {
    case ImageFormat::kPng:
      std::snprintf(size, sizeof size, "%d,%d", width_px, height_px);
      return std::string("set terminal pngcairo size ") + size +
             " enhanced font 'DejaVu Sans,13' linewidth 1.5";
    case ImageFormat::kSvg:
      std::snprintf(size, sizeof size, "%d,%d", width_px, height_px);
      return std::string("set terminal svg size ") + size +
             " enhanced font 'DejaVu Sans,13' linewidth 1.5 background '#ffffff'";
    case ImageFormat::kPdf:
      std::snprintf(size, sizeof size, "%gin,%gin", width_px / 100.0, height_px / 100.0);
      return std::string("set terminal pdfcairo size ") + size +
             " enhanced font 'DejaVu Sans,11' linewidth 1.5";
    case ImageFormat::kGif:
      std::snprintf(size, sizeof size, "%d,%d", width_px, height_px);
      // 4/100 s a frame; optimize shares one colour table, which keeps the file small.
      return std::string("set terminal gif animate delay 4 loop 0 optimize size ") + size +
             " enhanced font 'DejaVu Sans,13'";
  }
  return "";
}

}  // namespace gaitcycle::cli
