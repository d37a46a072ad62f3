"""viscomp.batch: a pipeline of viscomp operations over many image files, on Dask.

A pipeline is a list of steps, each a callable img -> img or a string in the form of
`python3 -m viscomp.batch --pipeline`: steps separated by "|", each an imgproc function
name (or an alias below) followed by its keyword arguments as --name value:

    "grey | blur --gaussian 2 | canny --low 50 --high 150"
    "resize --size 640,480 --interp area | threshold --value 128 --max_value 255"

Aliases: grey (rgb_to_grey; a grey image passes through), blur --gaussian S
(gaussian_blur sigma=S), blur --median K (median_blur k=K). Values are read as int, float,
a comma-separated tuple of numbers, or else text.

run() reads, processes and writes every image in a Dask task (a LocalCluster of `workers`
processes by default, or the scheduler at `scheduler`): images are streamed (the client holds
only file names), each output is written atomically (a temporary file renamed into place), and
outputs that already exist are skipped, so a killed run resumes where it stopped. Dask
reschedules the tasks of a worker that dies.

    import viscomp.batch
    viscomp.batch.run("grey | canny --low 50 --high 150", "photos/", "edges/", workers=2)
"""

import argparse
import os
import sys
from pathlib import Path

from . import imgproc, io

IMAGE_EXTENSIONS = {".png", ".jpg", ".jpeg", ".pnm", ".pgm", ".ppm", ".pbm", ".bmp", ".tif", ".tiff",
                    ".gif", ".webp", ".exr", ".ico"}


def _value(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    if "," in text:
        return tuple(_value(t) for t in text.split(","))
    return text


def _grey(img):
    return imgproc.rgb_to_grey(img) if img.ndim == 3 and img.shape[2] >= 3 else img


class Step:
    """One operation of a pipeline: an imgproc function and its keyword arguments (picklable)."""

    def __init__(self, name, kwargs):
        self.name, self.kwargs = name, dict(kwargs)
        if name == "grey":
            return
        if name == "blur":
            if set(self.kwargs) == {"gaussian"}:
                self.name, self.kwargs = "gaussian_blur", {"sigma": self.kwargs["gaussian"]}
            elif set(self.kwargs) == {"median"}:
                self.name, self.kwargs = "median_blur", {"k": self.kwargs["median"]}
            else:
                raise ValueError("batch: step 'blur' takes --gaussian SIGMA or --median K")
        if not callable(getattr(imgproc, self.name, None)):
            raise ValueError(f"batch: unknown step '{name}' (an imgproc function, grey or blur)")

    def __call__(self, img):
        if self.name == "grey":
            return _grey(img)
        return getattr(imgproc, self.name)(img, **self.kwargs)

    def __repr__(self):
        return f"Step({self.name!r}, {self.kwargs!r})"


def parse_pipeline(text):
    """The steps of a pipeline string ("grey | blur --gaussian 2 | canny --low 50 --high 150")."""
    steps = []
    for part in text.split("|"):
        words = part.split()
        if not words:
            raise ValueError(f"batch: empty step in pipeline '{text}'")
        kwargs, i = {}, 1
        while i < len(words):
            if not words[i].startswith("--") or i + 1 >= len(words):
                raise ValueError(f"batch: step '{part.strip()}': options are --name value")
            kwargs[words[i][2:].replace("-", "_")] = _value(words[i + 1])
            i += 2
        steps.append(Step(words[0], kwargs))
    return steps


def _steps(pipeline):
    if isinstance(pipeline, str):
        return parse_pipeline(pipeline)
    return list(pipeline) if isinstance(pipeline, (list, tuple)) else [pipeline]


def apply(pipeline, img):
    """The pipeline applied to one array."""
    for step in _steps(pipeline):
        img = step(img)
    return img


def input_files(inputs):
    """The image files of a directory (sorted), or the given list of paths."""
    if isinstance(inputs, (str, os.PathLike)) and Path(inputs).is_dir():
        return sorted(str(p) for p in Path(inputs).iterdir() if p.suffix.lower() in IMAGE_EXTENSIONS)
    return [str(p) for p in inputs]


def output_path(path, out_dir, ext):
    return str(Path(out_dir) / (Path(path).stem + ext))


def process_file(steps, path, out_path):
    """One task: read, apply, write atomically. Returns the output path."""
    from . import set_threads

    set_threads(1)  # one Dask worker per core: no threads inside it
    io.write_image(out_path, apply(steps, io.read_image(path)))
    return out_path


def run(pipeline, inputs, out_dir, *, workers=2, scheduler=None, ext=".png", progress=True):
    """Runs the pipeline over inputs (a directory or a list of files) into out_dir on Dask.

    Returns the list of output paths (those already present are skipped, not redone).
    """
    from distributed import Client, LocalCluster, as_completed

    steps = _steps(pipeline)
    os.makedirs(out_dir, exist_ok=True)
    files = input_files(inputs)
    todo = [(p, output_path(p, out_dir, ext)) for p in files]
    todo = [(p, o) for p, o in todo if not os.path.exists(o)]
    outputs = [output_path(p, out_dir, ext) for p in files]
    if not todo:
        return outputs
    cluster = None if scheduler else LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                  dashboard_address=None)
    try:
        with Client(scheduler or cluster) as client:
            futures = client.map(process_file, [steps] * len(todo), [p for p, _ in todo], [o for _, o in todo],
                                 pure=False)
            bar = _progress_bar(len(futures)) if progress else None
            for f in as_completed(futures):
                f.result()  # raises the task's error, if any
                if bar:
                    bar.update(1)
            if bar:
                bar.close()
    finally:
        if cluster is not None:
            cluster.close()
    return outputs


def _progress_bar(total):
    try:
        from tqdm import tqdm

        return tqdm(total=total, unit="image")
    except ImportError:
        return _TextProgress(total)


class _TextProgress:
    def __init__(self, total):
        self.total, self.done = total, 0

    def update(self, n):
        self.done += n
        print(f"\rbatch: {self.done}/{self.total} images", end="", file=sys.stderr, flush=True)

    def close(self):
        print(file=sys.stderr)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m viscomp.batch",
                                 description="Runs a pipeline of viscomp operations over a directory of images on Dask.",
                                 epilog='example: python3 -m viscomp.batch --pipeline "grey|blur --gaussian 2|canny --low 50 --high 150" '
                                        "--in photos --out edges --workers 2")
    ap.add_argument("--pipeline", required=True)
    ap.add_argument("--in", dest="inputs", required=True, help="directory of images")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--scheduler", help="address of a Dask scheduler (default: a local cluster)")
    ap.add_argument("--ext", default=".png", help="output format by extension")
    args = ap.parse_args(argv)
    try:
        outs = run(args.pipeline, args.inputs, args.out, workers=args.workers, scheduler=args.scheduler, ext=args.ext)
    except Exception as e:  # one clear line, exit 1
        msg = str(e)
        print(msg if msg.startswith("batch:") else f"batch: {msg}", file=sys.stderr)
        return 1
    print(f"{len(outs)} images in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
