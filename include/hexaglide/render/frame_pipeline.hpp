#pragma once
/// Video frames: frame k+1 is rendered while frame k is encoded to PNG on another thread.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "hexaglide/render/renderer.hpp"

namespace hexaglide::render {

/// Renders frames with a Renderer on the calling thread and encodes them on one worker thread,
/// which hands each frame and its PNG bytes to `sink` in submission order (frame 0, 1, ...).
/// At most `max_pending` rendered frames wait for the encoder (submit blocks beyond).
class FramePipeline {
 public:
  /// Called on the worker thread, once per frame, in order, with the frame's picture and its
  /// PNG bytes (empty with Encoding::none). An exception it throws stops the pipeline: later
  /// frames are dropped, and every later submit() and finish() rethrows it.
  using Sink = std::function<void(int frame, const Image& image, std::vector<unsigned char>&& png)>;
  /// Whether the worker encodes each frame to PNG before the sink sees it.
  enum class Encoding { png, none };

  FramePipeline(Renderer& renderer, Sink sink, std::size_t max_pending = 2, Encoding encoding = Encoding::png);
  /// Waits for the frames submitted; an error not collected by finish() is swallowed.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  /// Renders the next frame (Renderer::draw_robot) and queues it for encoding.
  /// Rethrows a sink's exception from an earlier frame.
  void submit(const Robot& robot, const Pose& q, const IkResult& ik, View view, const SceneOptions& options = {});
  /// Queues an image already drawn.
  void submit(Image image);
  /// Waits until every submitted frame has reached the sink; rethrows a sink's exception.
  /// The pipeline accepts no frames after finish().
  void finish();
  /// Frames submitted so far.
  int submitted() const { return next_frame_; }

 private:
  void run();
  void rethrow_if_failed();

  Renderer& renderer_;
  Sink sink_;
  std::size_t max_pending_;
  Encoding encoding_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> queue_;
  bool closing_ = false;
  std::exception_ptr error_;
  int next_frame_ = 0;
  std::thread worker_;
};

}  // namespace hexaglide::render
