// SPDX-License-Identifier: MIT
#include "rotviz/app/output/frame_pipeline.hpp"

#include "rotviz/render/image/atomic_file.hpp"

namespace rotviz::app {

FramePipeline::FramePipeline(std::size_t depth, render::image::PngChannels channels) : channels_(channels) {
  free_.resize(depth == 0 ? 1 : depth);
  writer_ = std::thread([this] { run(); });
}

FramePipeline::~FramePipeline() {
  try {
    finish();
  } catch (...) {
    // The destructor runs on an error path already; the first error is the one reported.
  }
}

render::image::Image FramePipeline::take_buffer() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !free_.empty(); });
  render::image::Image image = std::move(free_.front());
  free_.pop_front();
  return image;
}

void FramePipeline::submit(render::image::Image image, std::filesystem::path path, int index, std::vector<render::image::PngText> text) {
  {
    std::lock_guard lock(mutex_);
    queued_.push_back(Job{std::move(image), std::move(path), index, std::move(text)});
  }
  changed_.notify_all();
}

std::vector<int> FramePipeline::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

std::size_t FramePipeline::written_count() const {
  std::lock_guard lock(mutex_);
  return written_.size();
}

bool FramePipeline::failed() const {
  std::lock_guard lock(mutex_);
  return error_ != nullptr;
}

void FramePipeline::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void FramePipeline::run() {
  render::image::PngEncodeOptions png;
  png.channels = channels_;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queued_.empty() || closing_; });
      if (queued_.empty()) return;  // closing and drained
      job = std::move(queued_.front());
      queued_.pop_front();
    }
    bool ok = false;
    std::exception_ptr error;
    {
      bool skip;
      {
        std::lock_guard lock(mutex_);
        skip = error_ != nullptr;  // after a failure, drain without writing
      }
      if (!skip) {
        try {
          png.text = std::move(job.text);
          const auto bytes = render::image::encode_png(job.image, png);
          render::image::write_file_atomically(job.path, bytes, render::image::Durability::process_crash_only);
          ok = true;
        } catch (...) {
          error = std::current_exception();
        }
      }
    }
    {
      std::lock_guard lock(mutex_);
      if (ok) written_.push_back(job.index);
      if (error && !error_) error_ = error;
      free_.push_back(std::move(job.image));
    }
    changed_.notify_all();
  }
}

}  // namespace rotviz::app
