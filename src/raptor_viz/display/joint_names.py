"""Joint names in incoming joint states: renamed by a ~name_map, and unknown ones
reported once each. No ROS.

The URDF names the Raptor's joints shoulder_azimuth ... jaw (config/raptor/joints.yaml).
A publisher of the thesis's time names them joint0 ... joint4 (thesis Code 5.4 and 5.7),
and a JointState whose names the URDF does not have moves nothing: robot_state_publisher
and raptor_state_publisher skip such names without a word, and the arm stands still as
if the data said so. So each node that takes joint states (raptor_state_publisher, the
console) maps the names it is told to map (~name_map: {old name: URDF name}) and says
once per name which ones it still does not know, with a hint how to map them.

Bounded whatever comes (issue 20): at most MAX_LISTED unknown names are remembered,
warned about and listed on /diagnostics, each cut to NAME_CHARS; any more are counted.
A message of 20,000 made-up names once cost 64 s of warnings with a spelling hint each
and a 1.28 MB status every second, with tf stopped meanwhile.
"""
import difflib
import re

#: A thesis-era name: joint0 ... jointN, numbered from the base (Code 5.7's order).
NUMBERED = re.compile(r"^joint(\d+)$")
#: Unknown names remembered and listed, at most; and the characters shown of each;
#: names beyond those counted, up to MAX_COUNTED (by hash: a few bytes each).
MAX_LISTED = 20
NAME_CHARS = 64
MAX_COUNTED = 100000


def shown(name):
    """A name as warnings show it: cut to NAME_CHARS."""
    return name if len(name) <= NAME_CHARS else name[:NAME_CHARS] + "..."


def parse_name_map(value, known):
    """~name_map as given (a dict, or None / {} for none) -> {old: new}. Every new name
    must be known: a map to a misspelt name would fail silently, so it is refused."""
    if value is None or value == "":
        return {}
    if not isinstance(value, dict):
        raise ValueError("~name_map must be a dict {old name: URDF name}, not %r" % (value,))
    result = {str(old): str(new) for old, new in value.items()}
    wrong = sorted(new for new in result.values() if new not in known)
    if wrong:
        raise ValueError("~name_map maps to %s, not in the URDF (its joints: %s)"
                         % (", ".join(wrong), ", ".join(known)))
    return result


def suggestion(name, known):
    """A likely URDF name for an unknown one, for the hint: the N-th joint for jointN
    (numbered from the base, as the thesis's Code 5.7), else the closest spelling, else
    the first joint."""
    known = list(known)
    match = NUMBERED.match(name)
    if match and int(match.group(1)) < len(known):
        return known[int(match.group(1))]
    close = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
    return close[0] if close else known[0]


class JointNames(object):
    """known: the joint names there are, in order (base to tool); name_map: {old: new}.
    what: what the names are checked against, for the warning ("the URDF")."""

    def __init__(self, known, name_map=None, what="the URDF"):
        self.known = list(known)
        self._known = set(self.known)
        self.name_map = dict(name_map or {})
        self.what = what
        self.unknown = {}        # name -> the source that first sent it (MAX_LISTED)
        self.unlisted = set()    # hashes of the unknown names beyond MAX_LISTED, counted
        self.unlisted_sources = set()
        self._cache = {}         # names as received -> (mapped names, unknown names)

    def map(self, names):
        """The names renamed by the map, as a tuple, and which of them are unknown."""
        key = tuple(names)
        cached = self._cache.get(key)
        if cached is None:
            mapped = tuple(self.name_map.get(name, name) for name in key)
            cached = (mapped, tuple(n for n in mapped if n not in self._known))
            if len(self._cache) < 1000:      # a publisher of random names: no leak
                self._cache[key] = cached
        return cached

    def check(self, names, source):
        """map(names), and the warnings to log now: one per unknown name, the first time
        any source sends it. Returns (mapped names, [warning text, ...])."""
        mapped, unknown = self.map(names)
        warnings = []
        for name in unknown:
            if name in self.unknown:
                continue
            if len(self.unknown) < MAX_LISTED:
                self.unknown[name] = source
                warnings.append(self.warning(name, source))
                continue
            first = not self.unlisted
            if len(self.unlisted) < MAX_COUNTED:
                self.unlisted.add(hash(name))
            self.unlisted_sources.add(source)
            if first:
                warnings.append("joint state from %s names more joints that are not in "
                                "%s: ignored, counted but no longer listed" % (source, self.what))
        return mapped, warnings

    def warning(self, name, source):
        name = shown(name)
        return ("joint state from %s names %s, which is not in %s: ignored (map it with "
                "~name_map, e.g. {%s: %s})" % (source, name, self.what, name,
                                               suggestion(name, self.known)))

    def summary(self):
        """One line for /diagnostics: the unknown names and who sent them, or ''."""
        listed = ", ".join("%s (from %s)" % (shown(name), source)
                           for name, source in sorted(self.unknown.items()))
        if self.unlisted:
            listed += "; and %s%d more from %s" % (
                "at least " if len(self.unlisted) >= MAX_COUNTED else "", len(self.unlisted),
                ", ".join(sorted(self.unlisted_sources)[:5]))
        return listed
