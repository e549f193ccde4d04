// SPDX-License-Identifier: MIT
#pragma once
/// Rendering overlapped with PNG encoding + writing: the caller's thread draws frames
/// (it owns the GL context), one writer thread encodes and writes them. Images travel through
/// two small bounded queues — `depth` buffers in all, reused frame after frame — so memory is
/// bounded (depth × width × height × 4 bytes) and the renderer waits when the writer lags.
///
/// Each frame is written with write_file_atomically (Durability::process_crash_only): a reader,
/// a kill or a crash sees the old file or the complete new one, never a truncated one.

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "rotviz/render/image/image.hpp"
#include "rotviz/render/image/png.hpp"

namespace rotviz::app {

class FramePipeline {
 public:
  /// Starts the writer thread with `depth` ≥ 1 image buffers, encoding with `channels`.
  FramePipeline(std::size_t depth, render::image::PngChannels channels);
  /// Waits for the writer (as finish() does) but never throws.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  /// A free buffer (its old pixels are garbage; its memory is reused). Blocks while all are queued.
  render::image::Image take_buffer();
  /// Queues `image` for `path`; frame `index` is reported by written() once its file is complete.
  /// `text`: the frame's text chunks (provenance::png_text).
  void submit(render::image::Image image, std::filesystem::path path, int index, std::vector<render::image::PngText> text);
  /// Frames whose file is complete, in write order.
  std::vector<int> written() const;
  std::size_t written_count() const;
  /// True once the writer failed (the failure is rethrown by finish()).
  bool failed() const;
  /// Waits until every queued frame is written, stops the writer, rethrows its first failure.
  void finish();

 private:
  struct Job {
    render::image::Image image;
    std::filesystem::path path;
    int index = 0;
    std::vector<render::image::PngText> text;
  };
  void run();

  render::image::PngChannels channels_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<render::image::Image> free_;
  std::deque<Job> queued_;
  std::vector<int> written_;
  std::exception_ptr error_;
  bool closing_ = false;
  std::thread writer_;  // last: started after everything it uses exists
};

}  // namespace rotviz::app
