// Finding the file an MTL texture map names, as exporters on other systems wrote it.
#include <algorithm>
#include <filesystem>

#include "vc/io/mesh_io.hpp"

namespace vc::io {

namespace {

namespace fs = std::filesystem;

bool same_ignoring_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::string find_texture(const std::string& directory, std::string_view written) {
  std::string rel(written);
  std::replace(rel.begin(), rel.end(), '\\', '/');
  const fs::path p(rel);
  const fs::path full = p.is_absolute() ? p : fs::path(directory) / p;
  std::error_code ec;
  if (fs::is_regular_file(full, ec)) return full.string();
  // Component by component from the first that is missing, each matched ignoring case.
  fs::path at = p.is_absolute() ? p.root_path() : fs::path(directory);
  if (at.empty()) at = ".";
  for (const fs::path& part : p.relative_path()) {
    const fs::path exact = at / part;
    if (fs::exists(exact, ec)) {
      at = exact;
      continue;
    }
    bool found = false;
    for (fs::directory_iterator it(at, ec), end; !ec && it != end; it.increment(ec))
      if (same_ignoring_case(it->path().filename().string(), part.string())) {
        at = it->path();
        found = true;
        break;
      }
    if (!found) return {};
  }
  return fs::is_regular_file(at, ec) ? at.string() : std::string();
}

}  // namespace vc::io
