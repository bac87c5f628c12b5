"""Random and mutated ROS messages of a given type, for the fuzz rostest
(fuzz_topics.py). No master: genpy messages only, from one seeded random.Random.

random_message(cls, rng, words): every field random, from lists of the values that break
code: floats nan, +-inf, +-1e308, -0.0, denormals; integers at their type's bounds;
strings empty, unicode, 10,000 characters long, wrong frame names, the names the graph
really uses (`words`: joint names, frames, the marker's name); stamps zero, far in the
future and now; arrays empty, of mismatched lengths, or huge (HUGE elements of a
primitive type, HUGE_MESSAGES of a message type).

mutate(message, rng, words): a copy of a valid message with one thing broken: one field,
one element, or one array emptied, cut, grown or made huge. Returns (copy, what).

finite_violations(message): the path and value of every non-finite float in a message,
for the outputs' check.
"""
import copy
import time
import math

import genpy
import roslib.message

#: Floats that break code that assumes a number.
FLOAT64 = [math.nan, math.inf, -math.inf, 1e308, -1e308, -0.0, 0.0, 1e-320, -5e-324,
           1.0, -1.0, math.pi, 1e9, -1e9, 2.0 ** 53, 1e-9]
#: The same within float32 (1e308 cannot be serialized as one).
FLOAT32 = [math.nan, math.inf, -math.inf, 3.4e38, -3.4e38, -0.0, 0.0, 1e-45, 1.0, -1.0,
           1e9, -1e9]
INT_BOUNDS = {"int8": (-2 ** 7, 2 ** 7 - 1), "uint8": (0, 2 ** 8 - 1),
              "byte": (-2 ** 7, 2 ** 7 - 1), "char": (0, 2 ** 8 - 1),
              "int16": (-2 ** 15, 2 ** 15 - 1), "uint16": (0, 2 ** 16 - 1),
              "int32": (-2 ** 31, 2 ** 31 - 1), "uint32": (0, 2 ** 32 - 1),
              "int64": (-2 ** 63, 2 ** 63 - 1), "uint64": (0, 2 ** 64 - 1)}
STRINGS = ["", " ", "/", "//", "\t\n", "\x00", "nan", "-inf", "1e308",
           "no_such_frame", "/no/such/frame", "../..", "%s%d{}{0}",
           "\u00fcn\u00efc\u00f8d\u00e9 \u2603 \U0001F980 \u062c\u0630\u0631 \u4e2d",
           "\u202e\u200b\ufeff", "x" * 10000]
#: Elements in a huge array of a primitive type, and of a message type.
HUGE = 100000
HUGE_MESSAGES = 2000
#: The largest seconds a stamp can carry (uint32), and a far-future one.
MAX_SECS = 2 ** 32 - 1
FAR_FUTURE_SECS = 4000000000


def message_class(type_name):
    cls = roslib.message.get_message_class(type_name)
    if cls is None:
        raise ValueError("no message class %s" % type_name)
    return cls


def parse_type(slot_type):
    """'float64[]' -> ('float64', True, None); 'float64[9]' -> (.., True, 9);
    'string' -> ('string', False, None)."""
    if slot_type.endswith("]"):
        base, _, size = slot_type[:-1].partition("[")
        return base, True, int(size) if size else None
    return slot_type, False, None


def is_primitive(base):
    return base in INT_BOUNDS or base in ("float32", "float64", "bool", "string", "time",
                                          "duration")


def now_secs():
    return int(time.time())


def random_time(rng, duration=False):
    if duration:
        return genpy.Duration(*rng.choice([(0, 0), (-2 ** 31, 0), (2 ** 31 - 1, 999999999),
                                           (rng.randint(-1000, 1000), rng.randint(0, 999999999))]))
    return genpy.Time(*rng.choice([(0, 0), (MAX_SECS, 999999999), (FAR_FUTURE_SECS, 0),
                                   (2 ** 31, 0), (2 ** 31 - 1, 999999999),
                                   (1, 0), (now_secs(), rng.randint(0, 999999999)),
                                   (now_secs() - rng.randint(1, 10 ** 6), 0),
                                   (now_secs() + rng.randint(1, 10 ** 6), 0)]))


def random_string(rng, words):
    roll = rng.random()
    if words and roll < 0.45:
        word = rng.choice(words)
        return rng.choice([word, word, "/" + word, word + "/", word.upper(), word + " ",
                           "fuzz/" + word])
    if roll < 0.9:
        return rng.choice(STRINGS)
    return "".join(chr(rng.choice([rng.randint(32, 126), rng.randint(0xa0, 0xd7ff),
                                   rng.randint(0xe000, 0x10ffff)]))
                   for _ in range(rng.randint(1, 40)))


def random_scalar(base, rng, words):
    if base == "float64":
        return rng.choice(FLOAT64) if rng.random() < 0.8 else rng.uniform(-1e3, 1e3)
    if base == "float32":
        return rng.choice(FLOAT32) if rng.random() < 0.8 else rng.uniform(-1e3, 1e3)
    if base == "bool":
        return rng.random() < 0.5
    if base == "string":
        return random_string(rng, words)
    if base in ("time", "duration"):
        return random_time(rng, base == "duration")
    low, high = INT_BOUNDS[base]
    return rng.choice([low, high, 0, 1, rng.randint(low, high)])


def array_length(base, rng, words, fixed):
    if fixed is not None:
        return fixed
    roll = rng.random()
    if roll < 0.04:
        return HUGE if is_primitive(base) else HUGE_MESSAGES
    if roll < 0.08:
        return 1000 if is_primitive(base) else 100
    if roll < 0.35 and words:
        return len(words) + rng.choice([-1, 0, 0, 1])
    return rng.choice([0, 0, 1, 2, 3, 5, 7, 8])


def random_array(base, rng, words, fixed=None, length=None):
    length = array_length(base, rng, words, fixed) if length is None else length
    length = max(0, length)
    if base in ("uint8", "char") and length >= 1000:
        return bytes(rng.getrandbits(8) for _ in range(length))
    if length > 1000 and is_primitive(base):
        # a huge array: a few distinct values repeated (random.Random is slow), names
        # made unique (a node that keeps every name it is sent grows with them)
        if base == "string":
            prefix = random_string(rng, words)[:20]
            return ["%s%d" % (prefix, i) for i in range(length)]
        pool = [random_scalar(base, rng, words) for _ in range(64)]
        return [pool[i % 64] for i in range(length)]
    if is_primitive(base):
        return [random_scalar(base, rng, words) for _ in range(length)]
    cls = message_class(base)
    return [random_message(cls, rng, words, depth=1) for _ in range(length)]


def random_message(cls, rng, words=(), depth=0):
    """A message of class cls with every field random (nested messages too; arrays in
    nested messages are kept short so that one message stays small enough to send)."""
    message = cls()
    for slot, slot_type in zip(cls.__slots__, cls._slot_types):
        base, is_array, fixed = parse_type(slot_type)
        if is_array:
            length = None
            if depth > 0 and fixed is None:
                length = rng.choice([0, 1, 2, 3, len(words) if words else 4])
            value = random_array(base, rng, words, fixed, length)
        elif is_primitive(base):
            value = random_scalar(base, rng, words)
        else:
            value = random_message(message_class(base), rng, words, depth + 1)
        setattr(message, slot, value)
    return message


# -- mutations --------------------------------------------------------------------------

def leaves(message, path=""):
    """(path, owner message, slot, index or None, slot type) of every field and array
    element of a message (of an array longer than 50: the array and 50 elements)."""
    found = []
    for slot, slot_type in zip(message.__slots__, message._slot_types):
        value = getattr(message, slot)
        here = "%s.%s" % (path, slot) if path else slot
        base, is_array, fixed = parse_type(slot_type)
        found.append((here, message, slot, None, slot_type))
        if is_array:
            for index in range(min(len(value), 50)):
                if is_primitive(base):
                    found.append(("%s[%d]" % (here, index), message, slot, index, base))
                else:
                    found.extend(leaves(value[index], "%s[%d]" % (here, index)))
        elif not is_primitive(base):
            found.extend(leaves(value, here))
    return found


def as_array(values, base):
    """values as the type genpy serializes for an array of base (bytes for uint8)."""
    if base in ("uint8", "char"):
        return bytes(v % 256 for v in values)
    return list(values)


def mutate(message, rng, words=()):
    """A deep copy of message with one thing broken; (copy, 'what was broken')."""
    mutated = copy.deepcopy(message)
    path, owner, slot, index, slot_type = rng.choice(leaves(mutated))
    base, is_array, fixed = parse_type(slot_type)
    if index is not None:             # one element of a primitive array
        current = list(getattr(owner, slot))
        value = random_scalar(base, rng, words)
        current[index] = value
        setattr(owner, slot, as_array(current, base))
        return mutated, "%s = %s" % (path, short(value))
    if is_array:
        current = list(getattr(owner, slot))
        if fixed is not None:         # a fixed-length array: one element broken
            if current:
                current[rng.randrange(len(current))] = random_scalar(base, rng, words) \
                    if is_primitive(base) else random_message(message_class(base), rng, words, 1)
            what = "one element"
        else:
            what = rng.choice(["empty", "cut", "grow", "huge", "repeat", "reverse"])
            if what == "empty":
                current = []
            elif what == "cut":
                current = current[:rng.randint(0, max(0, len(current) - 1))]
            elif what == "grow":
                current = current + list(random_array(base, rng, words, length=rng.randint(1, 5)))
            elif what == "huge" and rng.random() < 0.5:
                # every array of the same length as this one grows alike (JointState's
                # name and position): a huge message that is otherwise consistent
                grow = HUGE if is_primitive(base) else HUGE_MESSAGES
                for other, other_type in zip(owner.__slots__, owner._slot_types):
                    other_base, other_array, other_fixed = parse_type(other_type)
                    if other != slot and other_array and other_fixed is None \
                            and len(getattr(owner, other)) == len(current):
                        grown = list(getattr(owner, other)) + list(random_array(
                            other_base, rng, words, length=grow))
                        setattr(owner, other, as_array(grown, other_base)
                                if is_primitive(other_base) else grown)
                current = current + list(random_array(base, rng, words, length=grow))
                what = "huge, with its parallel arrays"
            elif what == "huge":
                current = current + list(random_array(
                    base, rng, words, length=HUGE if is_primitive(base) else HUGE_MESSAGES))
            elif what == "repeat":
                current = current * rng.randint(2, 4)
            else:
                current = current[::-1]
        setattr(owner, slot, as_array(current, base) if is_primitive(base) else current)
        return mutated, "%s: %s (%d)" % (path, what, len(current))
    if is_primitive(base):
        value = random_scalar(base, rng, words)
    else:
        value = random_message(message_class(base), rng, words, 1)
    setattr(owner, slot, value)
    return mutated, "%s = %s" % (path, short(value))


def short(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


# -- the outputs' check -------------------------------------------------------------------

def finite_violations(message, max_stamp_s=None, path="", limit=20):
    """[(path, value)] of the non-finite floats in a genpy message (at most limit), and
    of its stamps (genpy.Time) later than max_stamp_s (s), if given."""
    found = []
    walk(message, path, found, limit, max_stamp_s)
    return found


def walk(value, path, found, limit, max_stamp_s):
    if len(found) >= limit:
        return
    if isinstance(value, float):
        if not math.isfinite(value):
            found.append((path, value))
        return
    if isinstance(value, genpy.Time):
        if max_stamp_s is not None and value.secs > max_stamp_s:
            found.append((path, value))
        return
    if isinstance(value, genpy.Message):
        for slot in value.__slots__:
            walk(getattr(value, slot), "%s.%s" % (path, slot) if path else slot, found, limit,
                 max_stamp_s)
        return
    if isinstance(value, (list, tuple)):
        for index, element in enumerate(value):
            if isinstance(element, float):
                if not math.isfinite(element):
                    found.append(("%s[%d]" % (path, index), element))
                    if len(found) >= limit:
                        return
            elif isinstance(element, (genpy.Message, genpy.Time, list, tuple)):
                walk(element, "%s[%d]" % (path, index), found, limit, max_stamp_s)
