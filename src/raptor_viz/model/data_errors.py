"""The one error type of a bad data file (config/raptor/*.yaml, or a copy given instead),
and how a process that meets one ends: with its one line, never a traceback.

Every loader and validator raises DataFileError (joints.RegistryError, health.ConfigError
and calibration.ConfigError are its names there). Its text is one line: the file, the key
path, what is wrong, e.g.

    config/raptor/health.yaml: health.stale_periods must be finite, not nan

Some modules read the joint registry when they are imported (kinematics, protocol), so a
bad joints.yaml or joint_limits.yaml is met before any main() could catch it. So that such
a process still ends with the one line, the first DataFileError a process creates puts a
hook in place (sys.excepthook): a DataFileError that nothing catches is printed as
"program: line" and the process exits with EXIT_BAD_DATA. Every other exception goes on
to the hook that was there before. It is installed only when an error exists, so a
process with good data keeps its hooks untouched (PyQt, for one, treats a replaced hook
differently).
"""
import os
import sys

#: Exit status of a command given a bad argument or input (every raptor_* command).
EXIT_BAD_INPUT = 2
#: Exit status of a process stopped by a bad data file: the commands' "bad input".
EXIT_BAD_DATA = EXIT_BAD_INPUT


class DataFileError(ValueError):
    """A data file that is missing, unreadable or breaks its schema.

    where: the file as shown to people (relative to the package, else as given; "" when
    the raiser has only the text and its caller names the file); key: the key path in it
    ("health.stale_periods", "joints[2].type"), "" for the file itself; problem: what is
    wrong, e.g. "must be finite, not nan".
    """

    def __init__(self, where, key, problem):
        self.where, self.key, self.problem = where, key, problem
        text = "%s %s" % (key, problem) if key else problem
        super(DataFileError, self).__init__("%s: %s" % (where, text) if where else text)
        _report_uncaught_data_errors_in_one_line()


def program_name():
    return os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "python3"


def _report_uncaught_data_errors_in_one_line():
    previous = sys.excepthook
    if getattr(previous, "reports_data_errors", False):
        return

    def report(kind, error, trace):
        if not issubclass(kind, DataFileError):
            previous(kind, error, trace)
            return
        sys.stderr.write("%s: %s\n" % (program_name(), error))
        sys.stdout.flush()
        sys.stderr.flush()
        # Only reached when nothing caught the error: at import or while loading, before
        # anything ran, so there is nothing for the interpreter's cleanup to finish, and
        # the status is the one every command gives bad input (plain exit would be 1).
        os._exit(EXIT_BAD_DATA)

    report.reports_data_errors = True
    sys.excepthook = report
