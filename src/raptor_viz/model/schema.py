"""Rules for the values of a data file, and the walk that applies them.

A schema is a tree of rules (model/validation.py has one per file of config/raptor, and
one for every file of config/vehicle).
rule.check(value, path, context) returns nothing or raises one DataFileError that names
the file (context.where), the key path ("health.stale_periods", "cad_frame.to_urdf[1][2]")
and what is wrong. The first problem found is the one reported, in a fixed order: the
value's type, then its keys (unknown ones in the file's order, then missing ones in the
schema's), then its range, then rules between keys.

The xacro checks of the model files (urdf/raptor_data_checks.xacro) word their lines the
same way; test/model/test_data_validation.py compares the two on every case of its table.
"""
import math
import re

from raptor_viz.model.data_errors import DataFileError

#: A key that code names: a joint, a link.
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def key_path(parts):
    """["joints", 2, "type"] -> "joints[2].type"."""
    text = ""
    for part in parts:
        if isinstance(part, int) and not isinstance(part, bool):
            text += "[%d]" % part
        else:
            text += ("." if text else "") + str(part)
    return text


class Context(object):
    """What a check needs besides the value: where the document came from (as shown to
    people) and the joints of joints.yaml (name -> kind, in order) that per-joint
    sections must name."""

    def __init__(self, where, joints=None):
        self.where = where
        self.joints = joints

    def fail(self, path, problem):
        raise DataFileError(self.where, key_path(path), problem)


def is_number(value):
    """A YAML int or float; YAML's true and false are not numbers."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _unit(unit):
    return " (%s)" % unit if unit else ""


class Number(object):
    """A finite number; positive (> 0), minimum (>=) and maximum (<=) bound it, whole
    asks for an integer. unit: how the file's comments give it, shown with a range
    error."""

    def __init__(self, unit=None, positive=False, minimum=None, whole=False, maximum=None):
        self.unit, self.positive, self.minimum, self.whole = unit, positive, minimum, whole
        self.maximum = maximum

    def check(self, value, path, context):
        if not is_number(value):
            context.fail(path, "must be a number, not %r" % (value,))
        if not math.isfinite(value):
            context.fail(path, "must be finite, not %r" % (value,))
        if self.whole and not isinstance(value, int):
            context.fail(path, "must be a whole number, not %r" % (value,))
        if self.positive and not value > 0:
            context.fail(path, "must be positive, not %r%s" % (value, _unit(self.unit)))
        if self.minimum is not None and value < self.minimum:
            context.fail(path, "must be at least %g, not %r%s"
                         % (self.minimum, value, _unit(self.unit)))
        if self.maximum is not None and value > self.maximum:
            context.fail(path, "must be at most %g, not %r%s"
                         % (self.maximum, value, _unit(self.unit)))


class Flag(object):
    """YAML's true or false."""

    def check(self, value, path, context):
        if not isinstance(value, bool):
            context.fail(path, "must be true or false, not %r" % (value,))


class Choice(object):
    """One of a few values (of the same type: 1 is not true)."""

    def __init__(self, *values):
        self.values = values

    def check(self, value, path, context):
        if not any(type(value) is type(v) and value == v for v in self.values):
            context.fail(path, "must be one of %s, not %r"
                         % (", ".join(str(v) for v in self.values), value))


class Text(object):
    """A string, not empty; identifier: a name code uses (letters, digits, _)."""

    def __init__(self, identifier=False):
        self.identifier = identifier

    def check(self, value, path, context):
        if not isinstance(value, str):
            context.fail(path, "must be a text, not %r" % (value,))
        if not value.strip():
            context.fail(path, "must not be empty")
        if self.identifier and not IDENTIFIER.match(value):
            context.fail(path, "must be a name of letters, digits and _, not %r" % (value,))


class List(object):
    """A list of `length` items (None: any length, at least one unless `empty`), each
    following item."""

    def __init__(self, item, length=None, what="items", empty=False):
        self.item, self.length, self.what, self.empty = item, length, what, empty

    def check(self, value, path, context):
        if not isinstance(value, list) or (self.length is not None
                                           and len(value) != self.length):
            context.fail(path, "must be a list of %s%s, not %r"
                         % ("%d " % self.length if self.length else "", self.what, value))
        if not value and not self.empty:
            context.fail(path, "must not be empty")
        for index, item in enumerate(value):
            self.item.check(item, path + [index], context)


def _mapping(value, path, context):
    if not isinstance(value, dict):
        context.fail(path, "must be a mapping of keys, not %r" % (value,))


class Optional(object):
    """A Section field that may be left out; when present, `rule` applies. For what a
    file has only when it applies (a vehicle's altimeter): never a default in its place,
    the reader says what it does without it."""

    def __init__(self, rule):
        self.rule = rule

    def check(self, value, path, context):
        self.rule.check(value, path, context)


class Section(object):
    """A mapping with exactly these keys (key, rule), in this order, except those whose
    rule is Optional; then `rules`, each f(value, path, context), for what holds between
    keys (a rule must see first whether an optional key is there)."""

    def __init__(self, fields, rules=()):
        self.fields = list(fields)
        self.rules = list(rules)

    def check(self, value, path, context):
        _mapping(value, path, context)
        known = [key for key, _ in self.fields]
        for key in value:
            if key not in known:
                context.fail(path + [key], "is not a known key (known: %s)" % ", ".join(known))
        for key, rule in self.fields:
            if key not in value:
                if isinstance(rule, Optional):
                    continue
                context.fail(path + [key], "is missing")
            rule.check(value[key], path + [key], context)
        for rule in self.rules:
            rule(value, path, context)


class PerJoint(object):
    """A mapping keyed by exactly the joints of joints.yaml (of `kind` only, if given);
    entry(kind) is the rule of one joint's value, as units differ by kind."""

    def __init__(self, entry, kind=None):
        self.entry, self.kind = entry, kind

    def check(self, value, path, context):
        _mapping(value, path, context)
        names = [n for n, k in context.joints.items() if self.kind in (None, k)]
        for key in value:
            if key not in names:
                context.fail(path + [key], "is not a %sjoint of joints.yaml"
                             % ("%s " % self.kind if self.kind else ""))
        for name in names:
            if name not in value:
                context.fail(path + [name], "is missing")
            self.entry(context.joints[name]).check(value[name], path + [name], context)


class Named(object):
    """A mapping, not empty, from names (identifiers) to values following `entry`."""

    def __init__(self, entry):
        self.entry = entry

    def check(self, value, path, context):
        _mapping(value, path, context)
        if not value:
            context.fail(path, "must not be empty")
        for key, item in value.items():
            if not isinstance(key, str) or not IDENTIFIER.match(key):
                context.fail(path + [key], "is not a name of letters, digits and _")
            self.entry.check(item, path + [key], context)


class Variant(object):
    """A mapping whose key `tag` says which of a few kinds it is, and so which keys it
    has: kinds is [(tag value, fields)], each fields as Section's (the tag's own key
    included). A vehicle shape (type box: size; cylinder: radius, length) is one; so is
    an allowed pair (reason never: min_distance_m ...). The tag is checked before the
    other keys, so a misspelt kind is named as such, not as a wrong set of keys."""

    def __init__(self, tag, kinds, rules=()):
        self.tag = tag
        self.choice = Choice(*[kind for kind, _ in kinds])
        self.sections = dict((kind, Section([(tag, self.choice)] + list(fields), rules))
                             for kind, fields in kinds)

    def check(self, value, path, context):
        _mapping(value, path, context)
        if self.tag not in value:
            context.fail(path + [self.tag], "is missing")
        self.choice.check(value[self.tag], path + [self.tag], context)
        self.sections[value[self.tag]].check(value, path, context)
