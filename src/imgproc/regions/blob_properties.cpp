// blob_properties: statistics, moments, boundary perimeter and shape measures per label.
#include "vc/imgproc/blob_properties.hpp"

#include "checks.hpp"
#include "vc/imgproc/boundary_trace.hpp"
#include "vc/imgproc/chain_code.hpp"

namespace vc::imgproc {

std::vector<BlobProperties> blob_properties(ImageView<const s32> labels,
                                            const std::vector<ComponentStats>& stats) {
  const char* op = "blob_properties";
  detail::check_not_empty(op, labels);
  detail::check_channels(op, labels, 1, 1);
  const Index count = Index(stats.size());
  std::vector<BlobProperties> out(std::size_t(std::max<Index>(0, count - 1)));
  const std::vector<Moments> m = label_moments(labels, count);
  // First pixels: the top row of each blob's box holds it, left of everything else there.
  for (Index l = 1; l < count; ++l) {
    BlobProperties& p = out[std::size_t(l - 1)];
    p.label = l;
    p.stats = stats[std::size_t(l)];
    p.moments = m[std::size_t(l)];
    check_arg(p.stats.area > 0 && p.stats.top >= 0 && p.stats.top < labels.height(), op, "stats",
              "do not belong to this label image");
    const s32* row = labels.row(p.stats.top);
    Index x = p.stats.left;
    while (x < p.stats.left + p.stats.width && row[x] != s32(l)) ++x;
    check_arg(x < p.stats.left + p.stats.width, op, "stats", "do not belong to this label image");
    p.first_pixel = {x, p.stats.top};
    p.perimeter = chain_perimeter(chain_code(trace_label_boundary(labels, p.first_pixel)));
    p.orientation = orientation(p.moments);
    p.eccentricity = eccentricity(p.moments);
    p.hu = hu_moments(p.moments);
  }
  return out;
}

}  // namespace vc::imgproc
