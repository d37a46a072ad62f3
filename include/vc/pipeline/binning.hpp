#pragma once
// Binning: the framebuffer is cut into kTileSize × kTileSize tiles (64, as llvmpipe); each
// primitive is appended to the bin of every tile its pixel box touches, in submission order,
// so a tile rasterised alone draws its primitives in the order they were submitted and the
// result does not depend on which thread draws which tile. A triangle is not binned into a
// tile that one of its edges excludes entirely (large thin triangles stay out of most bins).

#include "vc/pipeline/detail/frame.hpp"

namespace vc::pipeline {

// Sets the frame's tile grid.
void init_bins(detail::Frame& frame, Index fb_width, Index fb_height);
// Gives a chunk one empty bin per tile of the frame (reusing the bins it has).
void init_chunk_bins(const detail::Frame& frame, detail::FrameChunk& chunk);

// Appends primitive `id` (of `chunk`) with pixel box `box` to the chunk's bins it touches;
// `tri` (may be null) lets tiles outside an edge be skipped.
void bin_primitive(const detail::Frame& frame, detail::FrameChunk& chunk, std::uint32_t id,
                   const detail::PixelRect& box, const detail::TriangleSetup* tri);

}  // namespace vc::pipeline
