"""The write rule of every dock-tools writer (docs/tools.md, "Where outputs land").

A program writes only files it makes in this run. It never follows a symbolic link it did not
make, never writes a file that one of its inputs resolves to, and replaces an output by writing a
temporary file in the same directory and renaming it over the old one, so a reader sees the old
file or the whole new one, never a torn one, and bytes behind a link or a hard link are never
touched.

    from libdock_tools import safe_write
    safe_write.write_text("out/scores.md", text, inputs=[results_log, manifest])
    with safe_write.output_dir("out/report", inputs=[results_log]) as out:
        out.check_all(["index.html", "scores.png"])    # refuse before anything is written
        out.write_text("index.html", html)
        with out.open("scores.png", "wb") as fh:        # a file object; renamed into place on exit
            fig.savefig(fh, format="png")

`output_dir(path)` creates the directory when it is missing (its parents are followed: the user
named them), refuses it when its last component is a symbolic link or not a directory, and opens
it once (O_DIRECTORY | O_NOFOLLOW): every file is then created, checked and renamed relative to
that descriptor, so renaming the directory or planting a link at its path meanwhile does not move
a write elsewhere. The files inside are created with O_CREAT | O_EXCL | O_NOFOLLOW. Before the
temporary file is written and again just before the rename, the destination is checked: missing,
or a regular file that is none of the inputs (compared by device and inode, the inputs' links
followed). Anything else is refused with `OutputRefused` (one line naming the path and the
reason) and nothing is written at that path; a failed write leaves no temporary file behind.
"""

from __future__ import annotations

import contextlib
import errno
import io
import os
import secrets
import stat

__all__ = ["OutputRefused", "OutputDir", "output_dir", "as_output_dir", "write_text", "write_bytes",
           "open_for_write", "input_identities", "quote_path"]

_TMP_MARK = ".tmp-"
_NAME_KEEP = 200  # characters of the output's name kept in its temporary's name (NAME_MAX is 255)


class OutputRefused(Exception):
    """An output path the write rule refuses (a link, an input, not a regular file...): nothing was
    written there. str() is one line naming the path and the reason."""

    def __init__(self, path, reason):
        self.path = os.fspath(path)
        self.reason = reason
        super().__init__(f"{quote_path(self.path)}: {reason}")


def quote_path(path):
    """A path for a one-line message: bytes outside printable ASCII quoted as \\xNN (or \\uNNNN)."""
    out = []
    for ch in os.fspath(path):
        if " " <= ch <= "~":
            out.append(ch)
        elif ord(ch) < 0x100:
            out.append(f"\\x{ord(ch):02x}")
        elif 0xDC80 <= ord(ch) <= 0xDCFF:  # an undecodable byte of the file name (surrogateescape)
            out.append(f"\\x{ord(ch) - 0xDC00:02x}")
        else:
            out.append(f"\\u{ord(ch):04x}" if ord(ch) < 0x10000 else f"\\U{ord(ch):08x}")
    return "".join(out)


def input_identities(inputs):
    """{(st_dev, st_ino): path} of the inputs that exist, their links followed (what they resolve to)."""
    ids = {}
    for p in inputs or ():
        if p is None:
            continue
        try:
            st = os.stat(p)
        except (OSError, ValueError):
            continue
        ids.setdefault((st.st_dev, st.st_ino), os.fspath(p))
    return ids


def _check_name(name):
    name = os.fspath(name)
    if not name or name in (".", "..") or "/" in name or "\0" in name:
        raise ValueError(f"output name {name!r} is not a plain file name")
    return name


class OutputDir:
    """An output directory opened once; files are written relative to its descriptor. Use
    `output_dir()` to make one; close it (or use it as a context manager) when done."""

    def __init__(self, path, inputs=(), create=True):
        self.path = os.path.abspath(os.fspath(path))
        self.inputs = input_identities(inputs)
        self.made = []          # names written through this object, in order
        self._fd = _open_directory(self.path, create)

    # -- context manager
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        if self._fd is not None:
            try:
                if self.made:
                    os.fsync(self._fd)  # the renames are on disk too
            except OSError:
                pass
            os.close(self._fd)
            self._fd = None

    def __del__(self):
        if getattr(self, "_fd", None) is not None:
            os.close(self._fd)
            self._fd = None

    # -- the rule
    def file_path(self, name):
        return os.path.join(self.path, _check_name(name))

    def check(self, name):
        """Raises OutputRefused when `name` in this directory may not be written: a symbolic link, not
        a regular file, or a file one of the inputs resolves to. A missing name passes."""
        name = _check_name(name)
        try:
            st = os.stat(name, dir_fd=self._fd, follow_symlinks=False)
        except FileNotFoundError:
            return
        path = self.file_path(name)
        if stat.S_ISLNK(st.st_mode):
            try:
                target = f" to '{quote_path(os.readlink(name, dir_fd=self._fd))}'"
            except OSError:
                target = ""
            raise OutputRefused(path, f"a symbolic link{target} that this program did not make: not followed, "
                                      f"nothing written there (remove the link or choose another output path)")
        if not stat.S_ISREG(st.st_mode):
            raise OutputRefused(path, "exists and is not a regular file: nothing written there")
        hit = self.inputs.get((st.st_dev, st.st_ino))
        if hit is not None:
            same = "" if os.path.abspath(hit) == path else f" ('{quote_path(hit)}' resolves to it)"
            raise OutputRefused(path, f"is one of this command's inputs{same}: an output never replaces what "
                                      f"the command reads; nothing written there (choose another output path)")

    def check_all(self, names):
        """check() on every name first, so that a refusal comes before anything is written."""
        for n in names:
            self.check(n)

    # -- writing
    @contextlib.contextmanager
    def open(self, name, mode="wb", encoding="utf-8", newline=None):
        """A file object on a fresh temporary file beside `name`; on a clean exit it is flushed,
        fsynced and renamed over `name` (checked again first). On an exception the temporary is
        removed and `name` is left as it was. mode: "wb" or "w" (text, `encoding`)."""
        if mode not in ("wb", "w"):
            raise ValueError(f"mode {mode!r}: only 'w' and 'wb' are written through the rule")
        name = _check_name(name)
        self.check(name)
        tmp = f".{name[:_NAME_KEEP]}{_TMP_MARK}{os.getpid()}-{secrets.token_hex(4)}"
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o666,
                     dir_fd=self._fd)
        raw = os.fdopen(fd, "wb")
        fh = raw if mode == "wb" else io.TextIOWrapper(raw, encoding=encoding, newline=newline)
        try:
            yield fh
            fh.flush()
            os.fsync(raw.fileno())
            fh.close()
            self.check(name)  # a link or an input put there while the temporary was written
            os.rename(tmp, name, src_dir_fd=self._fd, dst_dir_fd=self._fd)
        except BaseException:
            with contextlib.suppress(OSError, ValueError):
                fh.close()
            with contextlib.suppress(OSError):
                os.unlink(tmp, dir_fd=self._fd)
            raise
        self.made.append(name)

    def write_bytes(self, name, data):
        """Writes `data` to `name` (temporary + rename); returns the file's path."""
        with self.open(name, "wb") as fh:
            fh.write(data)
        return self.file_path(name)

    def write_text(self, name, text, encoding="utf-8"):
        """Writes `text` to `name` (temporary + rename); returns the file's path."""
        return self.write_bytes(name, text.encode(encoding))


def _open_directory(path, create):
    parent, name = os.path.split(path)
    if not name:  # the root directory
        return os.open(path, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    if create:
        os.makedirs(parent, exist_ok=True)
    pfd = os.open(parent, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    try:
        if create:
            with contextlib.suppress(FileExistsError):
                os.mkdir(name, 0o777, dir_fd=pfd)
        try:
            st = os.stat(name, dir_fd=pfd, follow_symlinks=False)
        except FileNotFoundError:
            raise OutputRefused(path, "no such directory") from None
        if stat.S_ISLNK(st.st_mode):
            raise OutputRefused(path, "a symbolic link; an output directory is never reached through a link "
                                      "(name the directory it points to)")
        if not stat.S_ISDIR(st.st_mode):
            raise OutputRefused(path, "exists and is not a directory")
        try:
            return os.open(name, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_CLOEXEC, dir_fd=pfd)
        except OSError as exc:
            if exc.errno in (errno.ELOOP, errno.ENOTDIR):  # replaced by a link since the check
                raise OutputRefused(path, "changed into a link or a file while it was opened") from None
            raise
    finally:
        os.close(pfd)


def output_dir(path, inputs=(), create=True):
    """An OutputDir for `path` (created with its parents when missing unless create=False)."""
    return OutputDir(path, inputs, create)


def as_output_dir(out, inputs=()):
    """A context manager giving an OutputDir: `out` itself when it is one (left open: its owner
    closes it), else output_dir(out, inputs), closed on exit. For writers that take either."""
    if isinstance(out, OutputDir):
        return contextlib.nullcontext(out)
    return output_dir(out, inputs)


def _split(path):
    path = os.path.abspath(os.fspath(path))
    parent, name = os.path.split(path)
    if not name:
        raise ValueError(f"{path!r} names a directory, not a file")
    return parent, name


@contextlib.contextmanager
def open_for_write(path, mode="wb", inputs=(), encoding="utf-8", newline=None):
    """OutputDir.open for one file at `path` (its directory created when missing)."""
    parent, name = _split(path)
    with output_dir(parent, inputs) as out:
        with out.open(name, mode, encoding, newline) as fh:
            yield fh


def write_bytes(path, data, inputs=()):
    """Writes `data` at `path` under the rule; returns the absolute path."""
    parent, name = _split(path)
    with output_dir(parent, inputs) as out:
        return out.write_bytes(name, data)


def write_text(path, text, inputs=(), encoding="utf-8"):
    """Writes `text` at `path` under the rule; returns the absolute path."""
    parent, name = _split(path)
    with output_dir(parent, inputs) as out:
        return out.write_text(name, text, encoding)
