// SPDX-License-Identifier: MIT
#pragma once
/// One path from a figure to a file: a FigureRequest (figure_request.hpp) in, its file's bytes
/// out — PNG drawn by the GL backend with the process's one GL session (gl_session.hpp), PDF, SVG,
/// EPS and TikZ by the vector backend on the CPU, without a GL context. `rotviz render`, the
/// explorer and the Python module write stills through it; FrameWriter (frame_writer.hpp) writes
/// `rotviz animate`'s frames the same way.

#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/image.hpp"

namespace rotviz::app {

/// How a figure is written, beyond what it shows.
struct WriteOptions {
  bool latex = false;   ///< a PDF without its label text, and PATH.tex beside it (vector_output.hpp)
  bool times = false;   ///< time each stage (render --times); PNG: wait for the GL after each
  bool layout = false;  ///< PNG: measure the layout report (render --layout)
  render::image::Durability durability = render::image::Durability::flush_to_disk;
  /// Vector formats: the body made once for many figures (make_body of their options.body), not per figure.
  const render::figure::BodyGeometry* body = nullptr;
};

/// What was written.
struct WrittenFigure {
  std::size_t bytes = 0;
  int width = 0, height = 0;        ///< output pixels
  std::string alt_text;             ///< the alt text the file carries: of what the backend drew
  std::string layout_json;          ///< with WriteOptions::layout: the layout report (layout_json.hpp)
  std::vector<std::string> times;   ///< with WriteOptions::times: lines saying what drew and how long each stage took
};

/// Writes the figure at `path` in its format, atomically (the empty path: standard output).
/// Throws EnvironmentError when the file cannot be written (nothing is left at `path` then),
/// UsageError for a --latex PDF whose name TeX cannot read, and what the GL backend throws.
WrittenFigure write_figure(const FigureRequest& request, const std::filesystem::path& path,
                           const WriteOptions& options = {});

/// The file's bytes, as write_figure writes them (the explorer serves them; Python returns them);
/// `alt_text`, when given, gets the alt text they carry.
std::vector<std::uint8_t> figure_bytes(const FigureRequest& request, std::string* alt_text = nullptr);

/// The pixels of the figure's PNG (the Python module's arrays, the explorer's frames); `alt_text`,
/// when given, gets the alt text of what they show.
render::image::Image draw_figure(const FigureRequest& request, std::string* alt_text = nullptr);

/// Makes the process's GL session now, so that a failure shows at once (throws what the backend throws).
void start_gl();

/// Makes the GL session on another thread while the caller reads its input: opening Mesa (with
/// the libLLVM under llvmpipe) and compiling the shaders is most of a still's start-up, and needs
/// nothing of the figure. start_gl() and every draw wait for it. A failure there is dropped, for
/// the caller's own start_gl() to report (it tries again). Joins on destruction.
class EarlyGlSession {
 public:
  explicit EarlyGlSession(bool wanted);
  ~EarlyGlSession();
  EarlyGlSession(const EarlyGlSession&) = delete;
  EarlyGlSession& operator=(const EarlyGlSession&) = delete;

 private:
  std::thread thread_;
};

/// The PNG encoding of a figure of `request`: RGBA when its background is transparent, else RGB,
/// with provenance::png_text(request.record) and `alt_text` (of what was drawn) as its Description.
render::image::PngEncodeOptions png_options(const FigureRequest& request, const std::string& alt_text);

/// True when a --latex PDF may carry this file name: the .tex gives it to \includegraphics as it
/// is, and graphicx reads file names raw (render::vector::is_tex_safe_file_name).
bool latex_can_name(const std::string& file_name);

/// One PDF with a page per figure (`animate --video out.pdf`), recording `document` (its alt
/// text says what the pages show as a whole). Returns the file's size in bytes.
std::size_t write_pdf_pages(const std::filesystem::path& path, const std::vector<FigureRequest>& pages,
                            const provenance::Record& document);

}  // namespace rotviz::app
