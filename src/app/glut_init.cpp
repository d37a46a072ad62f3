// glutInit and what it decides: GLUT's command-line options, the display modes, the backend
// (a display or headless) and the VC_GLUT_* settings; freeglut's error and warning text.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "vc/app/glut.hpp"
#include "vc/core/error.hpp"

namespace vc::app {

std::unique_ptr<Backend> make_headless_backend();

namespace {

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}

long long env_integer(const char* name, long long lo, long long hi) {
  const char* v = env(name);
  if (!v) return -1;
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(v, &end, 10);
  if (errno != 0 || end == v || *end != '\0' || n < lo || n > hi)
    throw Error(ErrorCode::InvalidArgument, "glutInit", name,
                "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return n;
}

// -geometry WxH+X+Y (each part optional, as XParseGeometry).
void parse_geometry(const char* g, int& x, int& y, int& w, int& h) {
  int a = 0, b = 0;
  char sx = 0, sy = 0;
  if (std::sscanf(g, "%dx%d", &a, &b) == 2 && a > 0 && b > 0) {
    w = a;
    h = b;
  }
  const char* p = std::strpbrk(g, "+-");
  if (p && std::sscanf(p, "%c%d%c%d", &sx, &a, &sy, &b) == 4) {
    x = sx == '-' ? -a : a;
    y = sy == '-' ? -b : b;
  }
}

}  // namespace

Glut::Glut() : surface_factory_(make_gl_surface) {
  error_ = [this](const std::string& m) {
    std::fprintf(stderr, "freeglut %s%s\n",
                 program_.empty() ? "" : ("(" + program_ + "): ").c_str(), m.c_str());
    std::exit(1);
  };
  warning_ = [this](const std::string& m) {
    std::fprintf(stderr, "freeglut %s%s\n",
                 program_.empty() ? "" : ("(" + program_ + "): ").c_str(), m.c_str());
  };
  exit_ = [](int status) { std::exit(status); };
}

Glut::~Glut() = default;

void Glut::fatal(const std::string& message) {
  error_(message);
  // A handler that returns (glutInitErrorFunc's may): GLUT cannot go on.
  std::exit(1);
}

void Glut::warning(const std::string& message) {
  warning_(message);
}

void Glut::require_init(const char* function) {
  if (!initialised_)
    fatal(std::string(" ERROR:  Function <") + function +
          "> called without first calling 'glutInit'.");
}

void Glut::set_backend(std::unique_ptr<Backend> backend) {
  backend_ = std::move(backend);
}

bool Glut::headless() const {
  return backend_ && backend_->headless();
}

void Glut::init(int* argc, char** argv) {
  if (initialised_) fatal("illegal glutInit() reinitialization attempt");
  std::string display;
  if (argc && argv && *argc > 0 && argv[0]) program_ = argv[0];
  if (argc && argv) {
    // Take GLUT's options out of argv, as GLUT does, keeping the program's own.
    int out = 1;
    for (int i = 1; i < *argc; ++i) {
      const char* a = argv[i];
      if (!a) continue;
      if (!std::strcmp(a, "-display")) {
        if (++i >= *argc) fatal("-display parameter must be followed by display name");
        display = argv[i];
      } else if (!std::strcmp(a, "-geometry")) {
        if (++i >= *argc) fatal("-geometry parameter must be followed by window geometry settings");
        parse_geometry(argv[i], init_x_, init_y_, init_w_, init_h_);
      } else if (!std::strcmp(a, "-direct") || !std::strcmp(a, "-indirect") ||
                 !std::strcmp(a, "-gldebug") || !std::strcmp(a, "-sync")) {
        // Rendering is direct and in-process; GL errors are read with glGetError.
      } else if (!std::strcmp(a, "-iconic")) {
        init_iconic_ = true;
      } else {
        argv[out++] = argv[i];
      }
    }
    for (int i = out; i < *argc; ++i) argv[i] = nullptr;
    *argc = out;
  }

  frame_ms_ = int(env_integer("VC_GLUT_FRAME_MS", 1, 1000000));
  if (frame_ms_ < 0) frame_ms_ = 16;
  max_frames_ = env_integer("VC_GLUT_FRAMES", 1, 1000000000);
  if (const char* c = env("VC_GLUT_CAPTURE")) capture_ = c;
  if (const char* e = env("VC_GLUT_EVENTS")) {
    script_name_ = e;
    try {
      script_ = read_events_file(e);
    } catch (const Error& err) {
      // A bad events file is bad usage: exit 2 before the program draws anything.
      warning_(err.what());
      exit_(2);
      std::exit(2);
    }
    have_script_ = true;
  }

  if (!backend_) {
    const char* h = env("VC_GLUT_HEADLESS");
    const bool forced_headless = h && std::strcmp(h, "0") != 0;
    const bool forced_window = h && std::strcmp(h, "0") == 0;
    if (!display.empty()) setenv("DISPLAY", display.c_str(), 1);
    const char* d = env("DISPLAY");
    if (forced_headless || (!d && !forced_window)) {
      backend_ = make_headless_backend();
    } else {
      std::string why;
      backend_ = make_sdl2_backend(why);
      if (!backend_) fatal(std::string("failed to open display '") + (d ? d : "") + "'");
    }
  }
  virtual_ms_ = 0;
  initialised_ = true;
}

void Glut::init_window_position(int x, int y) {
  init_x_ = x;
  init_y_ = y;
}

void Glut::init_window_size(int width, int height) {
  // GLUT keeps the last valid size; non-positive sizes mean "the window system decides".
  if (width > 0 && height > 0) {
    init_w_ = width;
    init_h_ = height;
  }
}

void Glut::init_display_mode(unsigned m) {
  init_mode_ = m;
}

// glutInitDisplayString: GLUT 3.7's capability words, with "=N", ">=N" comparators accepted
// and the sizes ignored beyond on/off (the buffers have fixed depths).
void Glut::init_display_string(const std::string& s) {
  unsigned m = 0;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    std::string word = s.substr(i, j - i);
    i = j;
    if (word.empty()) continue;
    const std::size_t cmp = word.find_first_of("=<>!~");
    std::string value;
    if (cmp != std::string::npos) {
      value = word.substr(word.find_first_not_of("=<>!~", cmp) == std::string::npos
                              ? word.size()
                              : word.find_first_not_of("=<>!~", cmp));
      word = word.substr(0, cmp);
    }
    const bool zero = value == "0";
    if (word == "rgba" || word == "rgb") {
    } else if (word == "alpha") {
      if (!zero) m |= mode::kAlpha;
    } else if (word == "double") {
      if (!zero) m |= mode::kDouble;
    } else if (word == "single") {
      m &= ~mode::kDouble;
    } else if (word == "depth") {
      if (!zero) m |= mode::kDepth;
    } else if (word == "stencil") {
      if (!zero) m |= mode::kStencil;
    } else if (word == "acc" || word == "acca") {
      if (!zero) m |= mode::kAccum;
    } else if (word == "samples") {
      if (!zero) m |= mode::kMultisample;
    } else if (word == "stereo") {
      m |= mode::kStereo;
    } else if (word == "index") {
      m |= mode::kIndex;
    } else if (word == "luminance") {
      m |= mode::kLuminance;
    } else if (word == "red" || word == "green" || word == "blue" || word == "buffer" ||
               word == "conformant" || word == "num" || word == "slow" || word == "xvisual" ||
               word == "xstaticgray" || word == "xgrayscale" || word == "xstaticcolor" ||
               word == "xpseudocolor" || word == "xtruecolor" || word == "xdirectcolor" ||
               word == "borderless" || word == "aux") {
    } else {
      warning("WARNING - Display string token not recognized:  " + word);
    }
  }
  init_mode_ = m;
}

}  // namespace vc::app
