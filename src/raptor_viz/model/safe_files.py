"""Files the package writes, written safely: a temporary file of a random name in the
target's folder, created with O_EXCL (never through a link someone planted, never over a
file someone else made), then renamed over the target in one step, so that a reader sees
the old file or the new, never half of one. No ROS.

The new file takes the mode of the file it replaces (a 0600 serial.yaml stays 0600), or
the umask's default for a new one. A link at the target itself is replaced, not
followed: the caller decides (os.path.realpath) when a link is the user's own.
"""
import os
import stat
import tempfile


def default_mode():
    """0666 less the process's umask, as open() would create a file."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def replace_file(path, data):
    """Writes data (str, as UTF-8 with its newlines as they are, or bytes) to path."""
    folder = os.path.dirname(os.path.abspath(path))
    try:
        info = os.lstat(path)
        mode = stat.S_IMODE(info.st_mode) if stat.S_ISREG(info.st_mode) else default_mode()
    except FileNotFoundError:
        mode = default_mode()
    handle, temporary = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".",
                                         suffix=".part")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data.encode("utf-8") if isinstance(data, str) else data)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, path)
    except BaseException:
        try:
            os.unlink(temporary)
        except FileNotFoundError:
            pass
        raise
