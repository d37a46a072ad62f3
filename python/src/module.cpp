// The extension module viscomp._viscomp: the exception classes, threads and version, and the
// submodules (one binding file per C++ module or chapter).
#include <new>

#include "arrays.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

namespace py = pybind11;
using namespace vc;
using namespace vc::python;

namespace {

// viscomp.Error and its subclasses, each also a subclass of the built-in exception a Python
// user would catch: ValueError for bad arguments, OSError for files, TypeError for dtypes.
struct ErrorClasses {
  py::object base, argument, io, format, unsupported, limit, dtype;
};

py::object make_class(py::module_& m, const char* name, py::handle base, py::handle builtin,
                      const char* doc) {
  py::object cls = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      (std::string("viscomp.") + name).c_str(), doc, py::make_tuple(base, builtin).ptr(), nullptr));
  if (!cls) throw py::error_already_set();
  m.attr(name) = cls;
  return cls;
}

ErrorClasses& error_classes() {
  static ErrorClasses* classes = new ErrorClasses();  // lives as long as the interpreter
  return *classes;
}

}  // namespace

PYBIND11_MODULE(_viscomp, m) {
  m.doc() = "viscomp: image processing, image files and software OpenGL rendering on NumPy arrays";
  m.attr("__version__") = VC_VERSION;

  ErrorClasses& e = error_classes();
  e.base = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "viscomp.Error", "Base class of every viscomp error; str(e) is vc::Error's message.",
      PyExc_Exception, nullptr));
  m.attr("Error") = e.base;
  e.argument = make_class(m, "ArgumentError", e.base, PyExc_ValueError,
                          "A parameter out of range, or images of mismatched sizes or channels.");
  e.io = make_class(m, "IoError", e.base, PyExc_OSError,
                    "The operating system refused a file operation (open, read, write, rename).");
  e.format = make_class(m, "FormatError", e.base, PyExc_OSError,
                        "A file or byte string that is corrupt, truncated or not what it claims.");
  e.unsupported = make_class(m, "UnsupportedError", e.base, PyExc_ValueError,
                             "Valid input that this build of viscomp does not handle.");
  e.limit = make_class(m, "LimitError", e.base, PyExc_ValueError,
                       "Input that would need more memory or work than the configured limit.");
  e.dtype = make_class(m, "DTypeError", e.base, PyExc_TypeError,
                       "An array whose dtype or kind the operation does not take.");

  py::register_exception_translator([](std::exception_ptr p) {
    ErrorClasses& c = error_classes();
    try {
      if (p) std::rethrow_exception(p);
    } catch (const vc::Error& err) {
      py::handle cls = c.argument;
      switch (err.code()) {
        case ErrorCode::InvalidArgument:
          cls = c.argument;
          break;
        case ErrorCode::Io:
          cls = c.io;
          break;
        case ErrorCode::BadFormat:
          cls = c.format;
          break;
        case ErrorCode::Unsupported:
          cls = c.unsupported;
          break;
        case ErrorCode::LimitExceeded:
          cls = c.limit;
          break;
      }
      PyErr_SetString(cls.ptr(), err.what());
    } catch (const TypeMismatch& err) {
      PyErr_SetString(c.dtype.ptr(), err.what());
    }
  });

  m.def(
      "set_threads", [](int n) { vc::set_threads(n); }, py::arg("n"),
      R"(Sets viscomp's worker threads for the whole process (as cv2.setNumThreads).

n = 0 means every hardware thread. Results never depend on the thread count.

>>> viscomp.set_threads(2))");
  m.def(
      "threads", [] { return vc::threads(); }, "The number of worker threads in use.");

  m.def(
      "_reads_in_place",
      [](py::object img) { return InputImage(img, "_reads_in_place").is_view(); }, py::arg("img"),
      "True when viscomp reads this array's pixels in place (no copy): for tests and the curious.");

  auto io =
      m.def_submodule("io", "Image files: read and write every format, from paths and bytes.");
  bind_io(io);
  bind_io_compression(io.def_submodule(
      "compression", "The compression chapter's study codecs and the JPEG pipeline, written out."));
  bind_channel_order(m);
  auto imgproc = m.def_submodule("imgproc", "Image processing, named as vc::imgproc in C++.");
  bind_imgproc_point(imgproc);
  bind_imgproc_filter(imgproc);
  bind_imgproc_geometry(imgproc);
  bind_imgproc_regions(imgproc);
  auto scene = m.def_submodule("scene", "Scene rendering with viscomp's software OpenGL pipeline.");
  bind_scene(scene);
}
