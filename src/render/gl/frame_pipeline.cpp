#include "hexaglide/render/frame_pipeline.hpp"

#include <utility>

namespace hexaglide::render {

FramePipeline::FramePipeline(Renderer& renderer, Sink sink, std::size_t max_pending, Encoding encoding)
    : renderer_(renderer),
      sink_(std::move(sink)),
      max_pending_(max_pending == 0 ? 1 : max_pending),
      encoding_(encoding) {
  worker_ = std::thread([this] { run(); });
}

FramePipeline::~FramePipeline() {
  try {
    finish();
  } catch (...) {
  }
}

void FramePipeline::rethrow_if_failed() {
  if (error_) std::rethrow_exception(error_);
}

void FramePipeline::submit(const Robot& robot, const Pose& q, const IkResult& ik, View view,
                           const SceneOptions& options) {
  {
    std::lock_guard lock(mutex_);
    rethrow_if_failed();
  }
  submit(renderer_.draw_robot(robot, q, ik, view, options));
}

void FramePipeline::submit(Image image) {
  std::unique_lock lock(mutex_);
  if (closing_) throw std::logic_error("FramePipeline::submit after finish()");
  changed_.wait(lock, [this] { return queue_.size() < max_pending_ || error_; });
  rethrow_if_failed();
  queue_.push_back(std::move(image));
  ++next_frame_;
  changed_.notify_all();
}

void FramePipeline::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
  std::lock_guard lock(mutex_);
  rethrow_if_failed();
}

void FramePipeline::run() {
  int frame = 0;
  for (;;) {
    Image image;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      image = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
      if (error_) continue;  // a sink failed: drop the rest
    }
    try {
      sink_(frame, image, encoding_ == Encoding::png ? encode_png(image) : std::vector<unsigned char>{});
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      changed_.notify_all();
    }
    ++frame;
  }
}

}  // namespace hexaglide::render
