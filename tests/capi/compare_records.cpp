// compare_records OURS MESA: compares what one C test program wrote (record.h) when built
// against viscomp and against Mesa's OSMesa. Images: at most the record's fraction of pixels
// may differ by more than its levels in a channel (the program states both, and says why
// where they are looser than 0.5 % and 2 levels); ints exactly; floats to 1e-5 relative or
// 1e-6 absolute. Prints one line per item that differs and exits 1 if any does.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Item {
  std::string kind, name;
  int w = 0, h = 0, levels = 0;
  double fraction = 0;
  std::vector<unsigned char> pixels;
  std::vector<double> values;
};

std::vector<Item> read(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "compare_records: cannot open %s\n", path);
    std::exit(1);
  }
  std::vector<Item> items;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    Item it;
    ls >> it.kind >> it.name;
    if (it.kind == "image") {
      ls >> it.w >> it.h >> it.fraction >> it.levels;
      it.pixels.resize(std::size_t(it.w) * std::size_t(it.h) * 4);
      in.read(reinterpret_cast<char*>(it.pixels.data()), std::streamsize(it.pixels.size()));
    } else {
      int n = 0;
      ls >> n;
      it.values.resize(std::size_t(n));
      for (double& v : it.values) ls >> v;
    }
    if (!in && !in.eof()) break;
    items.push_back(std::move(it));
  }
  return items;
}

// Side-by-side PPM (ours | Mesa) of a differing image, when VC_CAPI_DUMP names a folder.
void dump(const Item& a, const Item& b) {
  const char* dir = std::getenv("VC_CAPI_DUMP");
  if (!dir) return;
  const std::string path = std::string(dir) + "/" + a.name + ".ppm";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P6\n%d %d\n255\n", a.w * 2, a.h);
  for (int y = a.h - 1; y >= 0; --y)
    for (const Item* s : {&a, &b})
      for (int x = 0; x < a.w; ++x)
        std::fwrite(&s->pixels[std::size_t((y * a.w + x) * 4)], 1, 3, f);
  std::fclose(f);
}

bool same(const Item& a, const Item& b) {
  if (a.kind != b.kind || a.name != b.name) {
    std::printf("item order differs: %s %s vs %s %s\n", a.kind.c_str(), a.name.c_str(),
                b.kind.c_str(), b.name.c_str());
    return false;
  }
  if (a.kind == "image") {
    if (a.w != b.w || a.h != b.h) {
      std::printf("%s: sizes differ\n", a.name.c_str());
      return false;
    }
    std::size_t over = 0, differ = 0;
    int max = 0;
    const std::size_t n = std::size_t(a.w) * std::size_t(a.h);
    for (std::size_t p = 0; p < n; ++p) {
      int m = 0;
      for (int c = 0; c < 4; ++c)
        m = std::max(m, std::abs(int(a.pixels[p * 4 + c]) - int(b.pixels[p * 4 + c])));
      max = std::max(max, m);
      over += m > a.levels;
      differ += m > 0;
    }
    const bool ok = double(over) <= a.fraction * double(n);
    std::printf("%s %s: %zu of %zu pixels over %d levels (allowed %.0f), %zu differ, max %d\n",
                ok ? "ok  " : "FAIL", a.name.c_str(), over, n, a.levels, a.fraction * double(n),
                differ, max);
    if (!ok) dump(a, b);
    return ok;
  }
  bool ok = a.values.size() == b.values.size();
  for (std::size_t i = 0; ok && i < a.values.size(); ++i) {
    const double x = a.values[i], y = b.values[i];
    ok = a.kind == "ints" ? x == y
                          : std::fabs(x - y) <= 1e-6 || std::fabs(x - y) <= 1e-5 * std::fabs(y);
  }
  if (!ok) {
    std::printf("FAIL %s %s: ours", a.kind.c_str(), a.name.c_str());
    for (double v : a.values) std::printf(" %.9g", v);
    std::printf(", Mesa");
    for (double v : b.values) std::printf(" %.9g", v);
    std::printf("\n");
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_records OURS MESA\n");
    return 2;
  }
  const std::vector<Item> ours = read(argv[1]), mesa = read(argv[2]);
  bool ok = ours.size() == mesa.size();
  if (!ok) std::printf("FAIL: %zu items vs Mesa's %zu\n", ours.size(), mesa.size());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < std::min(ours.size(), mesa.size()); ++i, ++checked)
    ok = same(ours[i], mesa[i]) && ok;
  std::printf("%zu items compared: %s\n", checked, ok ? "all match" : "differences");
  return ok && checked > 0 ? 0 : 1;
}
