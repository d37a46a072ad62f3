// viscomp demo [--out DIR]: runs every registered demo section and writes its pictures and
// an index.html that shows them (demo.hpp).
#include "demo.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "progress.hpp"
#include "vc/core/error.hpp"

namespace vc::cli {
namespace {

std::vector<DemoSection>& section_registry() {
  static std::vector<DemoSection> sections;
  return sections;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

struct Figure {
  std::string title, file, caption, command;
  Index width = 0, height = 0;
  int channels = 0;
  Depth depth = Depth::U8;
};

struct SectionResult {
  std::string title;
  std::vector<Figure> figures;
  std::string error;  // non-empty when the section failed part-way
};

// The command that makes a section's pictures without a subcommand of their own.
std::string demo_command(const std::string& section) {
  return "viscomp demo --only '" + section + "'";
}

class FileGallery final : public DemoGallery {
 public:
  explicit FileGallery(std::string out_dir) : out_(std::move(out_dir)) {}

  void add(const std::string& title, const std::string& file, const AnyImage& image,
           const std::string& caption, const std::string& command) override {
    // Pictures stay inside the output folder: a plain file name, no folders.
    check_arg(!file.empty() && file.find('/') == std::string::npos &&
                  file.find('\\') == std::string::npos && file != "." && file != ".." &&
                  file != "index.html",
              "demo", "file", "'" + file + "' must be a plain file name");
    io::WriteOptions o;
    if (!io::format_from_extension(file)) o.format = io::ImageFormat::Png;
    io::write_image((std::filesystem::path(out_) / file).string(), image, o);
    current->figures.push_back({title, file, caption,
                                command.empty() ? demo_command(current->title) : command,
                                image.width(), image.height(), image.channels(), image.depth()});
  }
  const std::string& out_dir() const override { return out_; }

  SectionResult* current = nullptr;

 private:
  std::string out_;
};

void write_text(const std::string& dir, const std::string& file, const std::string& text) {
  io::write_file_atomic((std::filesystem::path(dir) / file).string(),
                        std::as_bytes(std::span<const char>(text.data(), text.size())));
}

void write_index(const std::string& dir, const std::vector<SectionResult>& sections) {
  std::string html = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>viscomp demo</title>
<style>
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 72em; color: #222; }
h1 { font-weight: 600; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
nav a { margin-right: 1em; }
.figs { display: flex; flex-wrap: wrap; gap: 1.5em; }
figure { margin: 0; max-width: 34em; }
figure img { max-width: 100%; image-rendering: pixelated; border: 1px solid #ddd; }
figcaption { font-size: .9em; margin-top: .3em; }
figcaption .size { color: #777; }
figcaption code { display: block; margin-top: .3em; padding: .3em .5em; background: #f4f4f4;
  font-size: .85em; white-space: pre-wrap; word-break: break-all; user-select: all; }
.error { color: #a00; }
</style></head><body>
<h1>viscomp demo gallery</h1>
<nav>)";
  for (std::size_t i = 0; i < sections.size(); ++i)
    html += fmt::format("<a href=\"#s{}\">{}</a>", i, html_escape(sections[i].title));
  html += "</nav>\n";
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const SectionResult& s = sections[i];
    html += fmt::format("<h2 id=\"s{}\">{}</h2>\n", i, html_escape(s.title));
    if (!s.error.empty())
      html += fmt::format("<p class=\"error\">This section failed: {}</p>\n", html_escape(s.error));
    html += "<div class=\"figs\">\n";
    for (const Figure& f : s.figures) {
      html += fmt::format(
          "<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><figcaption><b>{1}</b>{2}"
          " <span class=\"size\">({3}&times;{4}, {5} channel{6}, {7})</span>"
          "<code>{8}</code></figcaption></figure>\n",
          html_escape(f.file), html_escape(f.title),
          f.caption.empty() ? "" : ". " + html_escape(f.caption), f.width, f.height, f.channels,
          f.channels == 1 ? "" : "s", to_string(f.depth), html_escape(f.command));
    }
    html += "</div>\n";
  }
  html += "</body></html>\n";
  write_text(dir, "index.html", html);
  // Every picture's file and command, a line each, for tests/cli/gallery_commands.sh.
  std::string commands;
  for (const SectionResult& s : sections)
    for (const Figure& f : s.figures) commands += f.file + "\t" + f.command + "\n";
  write_text(dir, "commands.txt", commands);
}

// The example programs' pictures (examples/, run by `make demo` into <out>/examples before the
// gallery is written): NAME.png with NAME.txt holding its title, caption and command, a line
// each.
SectionResult example_section(const std::string& out_dir) {
  SectionResult section{"Examples: one small program per topic (examples/)", {}, {}};
  const std::filesystem::path dir = std::filesystem::path(out_dir) / "examples";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return section;
  std::vector<std::filesystem::path> pictures;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".png") pictures.push_back(e.path());
  std::sort(pictures.begin(), pictures.end());
  for (const auto& p : pictures) {
    std::ifstream text(std::filesystem::path(p).replace_extension(".txt"));
    Figure f;
    std::getline(text, f.title);
    std::getline(text, f.caption);
    std::getline(text, f.command);
    if (f.title.empty()) f.title = p.stem().string();
    f.file = "examples/" + p.filename().string();
    try {
      const AnyImage img = io::read_image(p.string());
      f.width = img.width();
      f.height = img.height();
      f.channels = img.channels();
      f.depth = img.depth();
    } catch (const Error& e) {
      section.error = e.what();
      continue;
    }
    section.figures.push_back(std::move(f));
  }
  return section;
}

struct DemoOptions {
  std::string out = "out";
  std::string only;
  bool list = false;
  CommonOptions common;
};

const bool demo_registered = register_command(
    {"demo", Chapter::Gallery, "Write the demo gallery: every section's pictures and an index.html",
     "viscomp demo --out out && xdg-open out/index.html", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<DemoOptions>();
       app.add_option("--out", o->out, "Output folder (created if missing)")->capture_default_str();
       app.add_option("--only", o->only, "Run only the sections whose title contains this text");
       app.add_flag("--list", o->list, "List the sections and exit");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         const auto sections = demo_sections();
         if (o->list) {
           for (const auto& s : sections) std::cout << s.order << "\t" << s.title << "\n";
           return;
         }
         std::error_code ec;
         std::filesystem::create_directories(o->out, ec);
         if (ec || !std::filesystem::is_directory(o->out))
           throw Error(ErrorCode::Io, "demo", o->out, "cannot create the output folder");
         FileGallery gallery(o->out);
         std::vector<SectionResult> results;
         int failures = 0;
         Progress progress("demo", !o->common.quiet);
         long long done = 0;
         for (const auto& s : sections) {
           if (!o->only.empty() && s.title.find(o->only) == std::string::npos) continue;
           progress.stage(s.title);
           progress.step(++done, (long long)sections.size());
           results.push_back({s.title, {}, {}});
           gallery.current = &results.back();
           // A failing section is reported and the others still run, so one bug does not
           // hide the whole gallery; the command then exits 1.
           try {
             s.make(gallery);
           } catch (const std::exception& e) {
             results.back().error = e.what();
             std::cerr << "viscomp demo: section '" << s.title << "': " << e.what() << "\n";
             ++failures;
           }
           gallery.current = nullptr;
         }
         progress.finish();
         SectionResult examples = example_section(o->out);
         if (examples.title.find(o->only) != std::string::npos &&
             (!examples.figures.empty() || !examples.error.empty())) {
           if (!examples.error.empty()) ++failures;
           results.push_back(std::move(examples));
         }
         write_index(o->out, results);
         std::size_t pictures = 0;
         for (const auto& r : results) pictures += r.figures.size();
         std::cout << fmt::format("{} sections, {} pictures: {}\n", results.size(), pictures,
                                  (std::filesystem::path(o->out) / "index.html").string());
         if (failures)
           throw Error(ErrorCode::InvalidArgument, "demo", "sections",
                       fmt::format("{} section(s) failed (listed above)", failures));
       };
     }});

}  // namespace

bool register_demo_section(DemoSection section) {
  section_registry().push_back(std::move(section));
  return true;
}

std::vector<DemoSection> demo_sections() {
  auto s = section_registry();
  std::stable_sort(s.begin(), s.end(), [](const DemoSection& a, const DemoSection& b) {
    return a.order != b.order ? a.order < b.order : a.title < b.title;
  });
  return s;
}

}  // namespace vc::cli
