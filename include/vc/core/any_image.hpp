#pragma once
// AnyImage: an Image whose element type is known only at run time, for file I/O and the
// CLI. Algorithms take typed views; visit() hands the typed image to a generic lambda.
// It holds the depths of image files (u8, u16, s16, f32): label images (s32) are the
// results of algorithms, shown or saved through a conversion (label_colours, convert).

#include <variant>

#include "vc/core/image.hpp"

namespace vc {

class AnyImage {
 public:
  using Variant = std::variant<Image<u8>, Image<u16>, Image<s16>, Image<f32>>;

  AnyImage() = default;
  template <PixelType T>
  AnyImage(Image<T>&& img) : v_(std::move(img)) {}

  Depth depth() const { return static_cast<Depth>(v_.index()); }
  Index width() const { return std::visit([](const auto& i) { return i.width(); }, v_); }
  Index height() const { return std::visit([](const auto& i) { return i.height(); }, v_); }
  int channels() const { return std::visit([](const auto& i) { return i.channels(); }, v_); }
  bool empty() const { return std::visit([](const auto& i) { return i.empty(); }, v_); }

  template <PixelType T>
  bool holds() const { return std::holds_alternative<Image<T>>(v_); }
  template <PixelType T>
  Image<T>& get() { return std::get<Image<T>>(v_); }
  template <PixelType T>
  const Image<T>& get() const { return std::get<Image<T>>(v_); }

  template <class F>
  decltype(auto) visit(F&& f) { return std::visit(std::forward<F>(f), v_); }
  template <class F>
  decltype(auto) visit(F&& f) const { return std::visit(std::forward<F>(f), v_); }

  AnyImage clone() const {
    return std::visit([](const auto& i) { return AnyImage(i.clone()); }, v_);
  }

 private:
  Variant v_;
};

static_assert(std::variant_size_v<AnyImage::Variant> == 4);

}  // namespace vc
