// SPDX-License-Identifier: MIT
#pragma once
/// `rotviz animate`'s frames as files, in one format: each frame a FigureRequest
/// (figure_request.hpp), written as write_figure writes a still. PNG frames are drawn with the
/// process's GL session, held for the writer's life, and encoded on a writer thread
/// (FramePipeline: drawing overlaps encoding); vector frames are made on the CPU. Every frame is
/// written atomically, without the two fsyncs of a still (render::image::Durability::process_crash_only).

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/label_layout.hpp"

namespace rotviz::app {

class FrameWriter {
 public:
  /// Frames in `format`; `transparent`: PNG frames are RGBA; `layout_reports`: PNG frames'
  /// layout reports may be asked for (write's `layout`).
  FrameWriter(OutputFormat format, bool transparent, bool layout_reports = false);
  /// Waits for the queued frames (as finish() does) but never throws.
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Draws `frame` (its format is the writer's) and writes it at `path` as frame `index`, and
  /// its layout report (layout_json) at `layout` when given (PNG only). When `stop` is non-zero
  /// once it is drawn, the frame is dropped and false returned.
  bool write(const FigureRequest& frame, const std::filesystem::path& path, int index, const std::atomic<int>& stop,
             const std::optional<std::filesystem::path>& layout = std::nullopt);
  /// The label places the last PNG frame was drawn with (the next frame starts from them);
  /// null for vector frames, which lay their labels out on the CPU.
  const render::figure::LabelMemory* label_memory() const;
  /// What the last PNG frame drew (its alt text's source); null for vector frames.
  const render::figure::DrawnFigure* drawn() const;
  /// Frames whose file is complete.
  std::size_t written_count() const;
  /// True once a queued frame failed (finish() throws it).
  bool failed() const;
  /// Waits for every queued frame; the frames whose file is complete, in write order. Throws
  /// EnvironmentError for the first frame that could not be encoded or written.
  std::vector<int> finish();

 private:
  struct Png;
  OutputFormat format_;
  std::unique_ptr<Png> png_;  ///< PNG frames: the GL session's lock and the pipeline
  std::optional<render::figure::BodyGeometry> body_;  ///< vector frames: made for the first, kept for the rest
  std::vector<int> written_;                  ///< vector frames
};

}  // namespace rotviz::app
