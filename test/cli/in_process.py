"""A command's main() run in the test's own process, as its script would run it.

The scripts are three-line launchers (`sys.exit(main())`), and nearly all of the 0.6 to
1.5 s a `rosrun raptor_viz raptor_ik ...` took in a test was rosrun's package search and
Python's start and imports, paid again for each of some eighty bad-input cases. Those
run main() here (milliseconds); each command keeps tests that run the installed script
through rosrun, its exit code and its output (the locale tests, the first of each file).
"""
import collections
import contextlib
import io
import sys

Result = collections.namedtuple("Result", "returncode stdout stderr")


def run(main, args, stdin=""):
    """main(args) with `stdin` as standard input: Result(code, stdout, stderr), the
    outputs as bytes, as subprocess.run gives them; the code as sys.exit would make it
    (None 0, a message 1 with the message on stderr)."""
    out, err = io.StringIO(), io.StringIO()
    saved_stdin = sys.stdin
    sys.stdin = io.StringIO(stdin)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(list(args))
            except SystemExit as stop:
                code = stop.code
            if code is not None and not isinstance(code, int):
                err.write("%s\n" % code)
                code = 1
    finally:
        sys.stdin = saved_stdin
    return Result(code or 0, out.getvalue().encode(), err.getvalue().encode())
