#pragma once
// ImageView<T>: a non-owning, strided view of interleaved pixels. Image<T>: the owning,
// move-only image (copy with clone()).
//
// Memory layout (both types): channel c of pixel (x, y) lives at
//     reinterpret_cast<T*>(reinterpret_cast<std::byte*>(data) + y * stride_bytes) [x * channels +
//     c]
// with 0 <= x < width, 0 <= y < height, 0 <= c < channels (1..4, RGB(A) order), origin at
// the top-left. stride_bytes is signed: a vertical flip is a view with a negative stride.
// An Image's rows are padded to a multiple of 64 bytes and its first row is 64-byte aligned.
// Its memory comes from image_memory.hpp (large blocks are cached and reused).

#include <cstddef>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

#include "vc/core/error.hpp"
#include "vc/core/image_memory.hpp"
#include "vc/core/limits.hpp"
#include "vc/core/pixel.hpp"

namespace vc {

struct Size2 {
  Index width = 0;
  Index height = 0;
  friend bool operator==(const Size2&, const Size2&) = default;
};

struct Rect {
  Index x = 0, y = 0, width = 0, height = 0;
  friend bool operator==(const Rect&, const Rect&) = default;
};

template <PixelType T>
class ImageView {
 public:
  using value_type = T;
  using element_type = std::remove_const_t<T>;

  ImageView() = default;
  ImageView(T* data, Index width, Index height, int channels, Index stride_bytes)
      : data_(data), width_(width), height_(height), channels_(channels), stride_(stride_bytes) {}
  // A tightly packed buffer of width × height × channels elements.
  ImageView(T* data, Index width, Index height, int channels)
      : ImageView(data, width, height, channels, width * channels * Index(sizeof(T))) {}

  // Every view converts to a read-only view.
  operator ImageView<const element_type>() const requires(!std::is_const_v<T>) {
    return {data_, width_, height_, channels_, stride_};
  }

  T* data() const { return data_; }
  Index width() const { return width_; }
  Index height() const { return height_; }
  int channels() const { return channels_; }
  Index stride_bytes() const { return stride_; }
  Size2 size() const { return {width_, height_}; }
  bool empty() const { return width_ <= 0 || height_ <= 0 || data_ == nullptr; }
  // Elements in one row: width × channels.
  Index row_elements() const { return width_ * channels_; }
  // True when rows follow each other with no padding, so the view is one flat array.
  bool is_contiguous() const { return stride_ == row_elements() * Index(sizeof(T)); }

  T* row(Index y) const {
    using Byte = std::conditional_t<std::is_const_v<T>, const std::byte, std::byte>;
    return reinterpret_cast<T*>(reinterpret_cast<Byte*>(data_) + y * stride_);
  }
  T& at(Index x, Index y, int c = 0) const { return row(y)[x * channels_ + c]; }

  // The sub-region r; throws InvalidArgument when r is not inside the view.
  ImageView sub(Rect r) const {
    check_arg(r.x >= 0 && r.y >= 0 && r.width >= 0 && r.height >= 0 && r.x + r.width <= width_ &&
                  r.y + r.height <= height_,
              "ImageView::sub", "rect", "region is not inside the image");
    return {row(r.y) + r.x * channels_, r.width, r.height, channels_, stride_};
  }
  // The same pixels upside down (no copy).
  ImageView flipped_vertically() const {
    if (height_ == 0) return *this;
    return {row(height_ - 1), width_, height_, channels_, -stride_};
  }

 private:
  T* data_ = nullptr;
  Index width_ = 0;
  Index height_ = 0;
  int channels_ = 1;
  Index stride_ = 0;
};

template <PixelType T>
class Image {
  static_assert(!std::is_const_v<T>, "Image owns mutable pixels; use ImageView<const T>");

 public:
  using value_type = T;

  Image() = default;
  // Uninitialised pixels (like cv::Mat); use zeros() or fill() for defined contents.
  Image(Index width, Index height, int channels = 1) { allocate(width, height, channels); }
  static Image zeros(Index width, Index height, int channels = 1) {
    Image img(width, height, channels);
    if (img.bytes_) std::memset(img.storage_.get(), 0, img.bytes_);
    return img;
  }

  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;
  Image(Image&& o) noexcept { swap(o); }
  Image& operator=(Image&& o) noexcept {
    Image tmp(std::move(o));
    swap(tmp);
    return *this;
  }
  ~Image() = default;

  // A deep copy with the same size, channels and padding.
  Image clone() const {
    Image out(width_, height_, channels_);
    if (bytes_) std::memcpy(out.storage_.get(), storage_.get(), bytes_);
    return out;
  }

  T* data() { return reinterpret_cast<T*>(storage_.get()); }
  const T* data() const { return reinterpret_cast<const T*>(storage_.get()); }
  Index width() const { return width_; }
  Index height() const { return height_; }
  int channels() const { return channels_; }
  Index stride_bytes() const { return stride_; }
  Size2 size() const { return {width_, height_}; }
  bool empty() const { return width_ <= 0 || height_ <= 0; }
  Index row_elements() const { return width_ * channels_; }

  T* row(Index y) { return reinterpret_cast<T*>(storage_.get() + y * stride_); }
  const T* row(Index y) const { return reinterpret_cast<const T*>(storage_.get() + y * stride_); }
  T& at(Index x, Index y, int c = 0) { return row(y)[x * channels_ + c]; }
  const T& at(Index x, Index y, int c = 0) const { return row(y)[x * channels_ + c]; }

  ImageView<T> view() { return {data(), width_, height_, channels_, stride_}; }
  ImageView<const T> view() const { return {data(), width_, height_, channels_, stride_}; }
  ImageView<const T> cview() const { return view(); }
  operator ImageView<T>() { return view(); }
  operator ImageView<const T>() const { return view(); }

 private:
  struct PixelFree {
    std::size_t bytes = 0;
    void operator()(std::byte* p) const { detail::free_image_bytes(p, bytes); }
  };

  void allocate(Index width, Index height, int channels) {
    bytes_ = checked_image_bytes("Image", "size", width, height, channels, sizeof(T));
    width_ = width;
    height_ = height;
    channels_ = channels;
    stride_ = padded_stride(width, channels, sizeof(T));
    if (bytes_) storage_ = Storage(detail::allocate_image_bytes(bytes_), PixelFree{bytes_});
  }
  void swap(Image& o) noexcept {
    std::swap(storage_, o.storage_);
    std::swap(width_, o.width_);
    std::swap(height_, o.height_);
    std::swap(channels_, o.channels_);
    std::swap(stride_, o.stride_);
    std::swap(bytes_, o.bytes_);
  }

  using Storage = std::unique_ptr<std::byte[], PixelFree>;
  Storage storage_;
  Index width_ = 0;
  Index height_ = 0;
  int channels_ = 1;
  Index stride_ = 0;
  std::size_t bytes_ = 0;
};

// Checks that two views have the same size and channel count; names `op` on failure.
template <class A, class B>
void check_same_shape(std::string_view op, const A& a, const B& b) {
  check_arg(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(), op,
            "dst", "must have the size and channel count of the source");
}

}  // namespace vc
