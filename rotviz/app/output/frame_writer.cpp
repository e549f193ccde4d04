// SPDX-License-Identifier: MIT
#include "rotviz/app/output/frame_writer.hpp"

#include <mutex>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/output/frame_pipeline.hpp"
#include "rotviz/app/output/gl_session.hpp"
#include "rotviz/app/output/write_figure.hpp"

namespace rotviz::app {

struct FrameWriter::Png {
  explicit Png(bool transparent)
      : lock(gl_mutex()), gl(gl_session()),
        pipeline(3, transparent ? render::PngChannels::rgba : render::PngChannels::rgb) {
    gl.renderer.set_stage_timing(false);
    gl.overlay.set_layout_report(false);
  }
  std::unique_lock<std::mutex> lock;  // first: the session is ours until the pipeline is done
  GlSession& gl;
  FramePipeline pipeline;
};

FrameWriter::FrameWriter(OutputFormat format, bool transparent) : format_(format) {
  if (format == OutputFormat::png) png_ = std::make_unique<Png>(transparent);
}

FrameWriter::~FrameWriter() = default;  // the pipeline's destructor waits and never throws

bool FrameWriter::write(const FigureRequest& f, const std::filesystem::path& path, int index, const std::atomic<int>& stop) {
  if (!png_) {
    if (!body_) body_ = render::make_body(f.options.body);
    write_figure(f, path, WriteOptions{.durability = render::Durability::process_crash_only, .body = &*body_});
    written_.push_back(index);
    return true;
  }
  render::Image image = png_->pipeline.take_buffer();
  png_->gl.renderer.render_into(image, f.input, f.options, png_->gl.overlay.pass(f.analysis, f.options, f.extras));
  if (stop.load() != 0) return false;  // drop the frame just drawn: stop as soon as asked
  png_->pipeline.submit(std::move(image), path, index, provenance::png_text(f.record));
  return true;
}

std::size_t FrameWriter::written_count() const { return png_ ? png_->pipeline.written_count() : written_.size(); }

bool FrameWriter::failed() const { return png_ && png_->pipeline.failed(); }

std::vector<int> FrameWriter::finish() {
  if (!png_) return written_;
  try {
    png_->pipeline.finish();
  } catch (const render::FileWriteError& e) {
    throw EnvironmentError(e.what());
  } catch (const render::PngError& e) {
    throw EnvironmentError(e.what());
  }
  return png_->pipeline.written();
}

}  // namespace rotviz::app
