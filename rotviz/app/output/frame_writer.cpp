// SPDX-License-Identifier: MIT
#include "rotviz/app/output/frame_writer.hpp"

#include <mutex>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/output/frame_pipeline.hpp"
#include "rotviz/app/output/gl_session.hpp"
#include "rotviz/app/output/layout_json.hpp"
#include "rotviz/app/output/write_figure.hpp"
#include "rotviz/render/image/atomic_file.hpp"

namespace rotviz::app {

struct FrameWriter::Png {
  Png(bool transparent, bool layout_reports)
      : lock(gl_mutex()), gl(gl_session()),
        pipeline(3, transparent ? render::image::PngChannels::rgba : render::image::PngChannels::rgb) {
    gl.renderer.set_stage_timing(false);
    gl.overlay.set_layout_report(layout_reports);
  }
  std::unique_lock<std::mutex> lock;  // first: the session is ours until the pipeline is done
  GlSession& gl;
  FramePipeline pipeline;
};

FrameWriter::FrameWriter(OutputFormat format, bool transparent, bool layout_reports) : format_(format) {
  if (format == OutputFormat::png) png_ = std::make_unique<Png>(transparent, layout_reports);
}

FrameWriter::~FrameWriter() = default;  // the pipeline's destructor waits and never throws

bool FrameWriter::write(const FigureRequest& f, const std::filesystem::path& path, int index, const std::atomic<int>& stop,
                        const std::optional<std::filesystem::path>& layout) {
  if (!png_) {
    if (!body_) body_ = render::figure::make_body(f.options.body);
    write_figure(f, path, WriteOptions{.durability = render::image::Durability::process_crash_only, .body = &*body_});
    written_.push_back(index);
    return true;
  }
  render::image::Image image = png_->pipeline.take_buffer();
  png_->gl.renderer.render_into(image, f.input, f.options, png_->gl.overlay.pass(f.analysis, f.options, f.extras));
  if (stop.load() != 0) return false;  // drop the frame just drawn: stop as soon as asked
  if (layout) {
    try {
      render::image::write_file_atomically(*layout, layout_json(render::figure::scaled(png_->gl.overlay.last_report().layout,
                                                                        f.options.output.supersample)),
                                    render::image::Durability::process_crash_only);
    } catch (const render::image::FileWriteError& e) {
      throw EnvironmentError(e.what());
    }
  }
  provenance::Record record = f.record;  // with the alt text of what the overlay saw drawn
  record.alt_text = request_alt_text(f, png_->gl.overlay.last_report().drawn);
  png_->pipeline.submit(std::move(image), path, index, provenance::png_text(record));
  return true;
}

const render::figure::LabelMemory* FrameWriter::label_memory() const {
  return png_ ? &png_->gl.overlay.last_report().label_layout.memory : nullptr;
}

const render::figure::DrawnFigure* FrameWriter::drawn() const { return png_ ? &png_->gl.overlay.last_report().drawn : nullptr; }

std::size_t FrameWriter::written_count() const { return png_ ? png_->pipeline.written_count() : written_.size(); }

bool FrameWriter::failed() const { return png_ && png_->pipeline.failed(); }

std::vector<int> FrameWriter::finish() {
  if (!png_) return written_;
  try {
    png_->pipeline.finish();
  } catch (const render::image::FileWriteError& e) {
    throw EnvironmentError(e.what());
  } catch (const render::image::PngError& e) {
    throw EnvironmentError(e.what());
  }
  return png_->pipeline.written();
}

}  // namespace rotviz::app
