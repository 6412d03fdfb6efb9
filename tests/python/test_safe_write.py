"""The write rule (libdock_tools.safe_write): outputs are made by temporary + rename, never through a
link, never over an input; refusals write nothing."""

import os
import stat

import pytest

from libdock_tools import safe_write
from libdock_tools.safe_write import OutputRefused


def _leftovers(d):
    return [n for n in os.listdir(d) if ".tmp-" in n]


def test_writes_and_replaces_by_rename(tmp_path):
    p = tmp_path / "a.md"
    assert safe_write.write_text(p, "one\n") == str(p)
    assert p.read_text() == "one\n"
    ino = p.stat().st_ino
    safe_write.write_bytes(p, b"two\n")
    assert p.read_bytes() == b"two\n"
    # replaced by a rename (a new inode), not rewritten in place
    assert p.stat().st_ino != ino
    assert _leftovers(tmp_path) == []
    # the mode is open()'s: 0o666 less the umask
    um = os.umask(0)
    os.umask(um)
    assert stat.S_IMODE(p.stat().st_mode) == 0o666 & ~um


def test_a_link_at_the_output_path_is_refused_and_not_followed(tmp_path):
    data = tmp_path / "results.lcmlog"
    data.write_bytes(b"precious")
    out = tmp_path / "report"
    out.mkdir()
    (out / "scores.md").symlink_to("../results.lcmlog")
    with pytest.raises(OutputRefused, match=r"report/scores.md: a symbolic link to '../results.lcmlog'"):
        safe_write.write_text(out / "scores.md", "# md\n")
    assert data.read_bytes() == b"precious"
    assert os.readlink(out / "scores.md") == "../results.lcmlog"
    assert _leftovers(out) == []


def test_a_dangling_link_is_refused_and_its_target_not_created(tmp_path):
    (tmp_path / "x.png").symlink_to(tmp_path / "elsewhere.png")
    with pytest.raises(OutputRefused, match="symbolic link"):
        safe_write.write_bytes(tmp_path / "x.png", b"png")
    assert not (tmp_path / "elsewhere.png").exists()


def test_an_input_at_the_output_path_is_refused(tmp_path):
    log = tmp_path / "run.lcmlog"
    log.write_bytes(b"log bytes")
    with pytest.raises(OutputRefused, match="is one of this command's inputs"):
        safe_write.write_bytes(log, b"png", inputs=[log])
    assert log.read_bytes() == b"log bytes"
    # a hard link of an input is the input
    os.link(log, tmp_path / "run.png")
    with pytest.raises(OutputRefused, match=r"inputs \('.*run.lcmlog' resolves to it\)"):
        safe_write.write_bytes(tmp_path / "run.png", b"png", inputs=[log])
    assert log.read_bytes() == b"log bytes"
    # an input named through a link resolves to the output path
    (tmp_path / "named.lcmlog").symlink_to(log)
    with pytest.raises(OutputRefused, match="inputs"):
        safe_write.write_bytes(log, b"png", inputs=[tmp_path / "named.lcmlog"])
    assert log.read_bytes() == b"log bytes"
    # inputs that do not exist are ignored; another file is written
    assert safe_write.write_bytes(tmp_path / "other.png", b"png", inputs=[tmp_path / "missing", log])


def test_not_a_regular_file_is_refused(tmp_path):
    (tmp_path / "d.md").mkdir()
    with pytest.raises(OutputRefused, match="not a regular file"):
        safe_write.write_text(tmp_path / "d.md", "x")
    os.mkfifo(tmp_path / "f.md")
    with pytest.raises(OutputRefused, match="not a regular file"):
        safe_write.write_text(tmp_path / "f.md", "x")


def test_the_output_directory_may_not_be_a_link_or_a_file(tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    (tmp_path / "link").symlink_to(real)
    with pytest.raises(OutputRefused, match=r"link: a symbolic link; an output directory is never reached"):
        safe_write.output_dir(tmp_path / "link")
    with pytest.raises(OutputRefused, match="symbolic link"):
        safe_write.write_text(tmp_path / "link" / "a.md", "x")
    assert os.listdir(real) == []
    (tmp_path / "file").write_text("f")
    with pytest.raises(OutputRefused, match="not a directory"):
        safe_write.output_dir(tmp_path / "file")
    with pytest.raises(OutputRefused, match="no such directory"):
        safe_write.output_dir(tmp_path / "absent", create=False)
    # missing directories are made, parents included
    with safe_write.output_dir(tmp_path / "new" / "deeper") as out:
        out.write_text("a.md", "a")
    assert (tmp_path / "new" / "deeper" / "a.md").read_text() == "a"


def test_writes_stay_in_the_directory_that_was_opened(tmp_path):
    victim = tmp_path / "victim"
    victim.mkdir()
    with safe_write.output_dir(tmp_path / "out") as out:
        os.rename(tmp_path / "out", tmp_path / "moved")
        (tmp_path / "out").symlink_to(victim)     # a link planted at the directory's path meanwhile
        out.write_text("a.md", "a")
    assert (tmp_path / "moved" / "a.md").read_text() == "a"
    assert os.listdir(victim) == []


def test_a_link_planted_while_the_temporary_is_written_is_refused(tmp_path):
    target = tmp_path / "target"
    target.write_text("keep")
    with safe_write.output_dir(tmp_path / "out") as out:
        with pytest.raises(OutputRefused, match="symbolic link"):
            with out.open("a.md", "w") as fh:
                fh.write("text")
                os.symlink(target, tmp_path / "out" / "a.md")
        assert _leftovers(out.path) == []
    assert target.read_text() == "keep"
    assert os.path.islink(tmp_path / "out" / "a.md")


def test_an_error_while_writing_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    p = tmp_path / "a.md"
    p.write_text("old")
    with pytest.raises(RuntimeError):
        with safe_write.open_for_write(p, "w") as fh:
            fh.write("half")
            raise RuntimeError("drawing failed")
    assert p.read_text() == "old" and _leftovers(tmp_path) == []


def test_check_all_refuses_before_anything_is_written(tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "z.md").symlink_to("/nonexistent")
    with safe_write.output_dir(tmp_path / "out") as out:
        with pytest.raises(OutputRefused):
            out.check_all(["a.md", "b.png", "z.md"])
    assert sorted(os.listdir(tmp_path / "out")) == ["z.md"]


def test_names_must_be_plain_and_long_names_work(tmp_path):
    with safe_write.output_dir(tmp_path) as out:
        for bad in ("", ".", "..", "a/b"):
            with pytest.raises(ValueError):
                out.write_text(bad, "x")
        name = "n" * 250 + ".md"
        out.write_text(name, "long")
    assert (tmp_path / name).read_text() == "long"
    with pytest.raises(ValueError, match="names a directory"):
        safe_write.write_text("/", "x")


def test_text_mode_and_encoding(tmp_path):
    with safe_write.open_for_write(tmp_path / "t.csv", "w", encoding="utf-8") as fh:
        fh.write("ü,1\n")
    assert (tmp_path / "t.csv").read_bytes() == "ü,1\n".encode()
    with pytest.raises(ValueError, match="only 'w' and 'wb'"):
        with safe_write.open_for_write(tmp_path / "t.csv", "a"):
            pass


def test_messages_quote_unprintable_bytes(tmp_path):
    name = os.fsdecode(b"bad\x1b[2Jname\xff.md")
    (tmp_path / name).symlink_to("x")
    with pytest.raises(OutputRefused) as ei:
        safe_write.write_text(tmp_path / name, "x")
    msg = str(ei.value)
    assert "bad\\x1b[2Jname\\xff.md" in msg and "\x1b" not in msg and "\n" not in msg
