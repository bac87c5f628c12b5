"""The console's self-report: what it shows, as JSON, for tests and for monitoring.

Qt: it reads Qt widgets (their geometry on the screen), though it imports no Qt itself.
report() reads a ConsoleWindow's data: its rows, link status and last batch, its history,
plots, camera, rviz and meters; write() puts it into a file with one atomic replace, so
that a reader (test/rostest/check_console) never sees half a report.
"""
import json
import math
import time

from raptor_viz.console import table_model
from raptor_viz.link.health import FLAG_OUT_OF_LIMITS
from raptor_viz.model import safe_files


def geometry_of(widget):
    """[x, y, width, height] of a widget on the screen, or None if it is not shown."""
    if widget is None or not widget.isVisible():
        return None
    origin = widget.mapToGlobal(widget.rect().topLeft())
    return [origin.x(), origin.y(), widget.width(), widget.height()]


def finite_or_none(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def badge(shown, label):
    """A banner badge's (title, detail, level) as a dict, with the text it paints and
    whether it is on the screen; None while it is hidden."""
    if shown is None:
        return None
    title, detail, level = shown
    return {"title": title, "detail": detail, "level": table_model.level_name(level),
            "text": label.text(), "visible": label.isVisible()}


def silent_parts(banner):
    """The silent-parts badge (link_banner.silent_parts_text), or None while every part
    reports: title ("CLEARANCE NOT CHECKED", "3 PARTS SILENT"), detail (the silences'
    texts joined by "; "), level ("ERROR"), text (as painted), visible, and per part its
    node, text and since (the console's time of the update that first named it)."""
    shown = badge(banner.silent_shown, banner.silent)
    if shown is not None:
        shown["nodes"] = [s.node for s in banner.silences]
        shown["texts"] = [s.text for s in banner.silences]
        shown["since"] = [banner.silent_since.get(s.node) for s in banner.silences]
    return shown


def report(console):
    """What the console (a ConsoleWindow) shows, as plain data."""
    rows = [{"name": r.name, "texts": list(r.texts), "level": table_model.level_name(r.level),
             "value": finite_or_none(r.value), "unit": r.unit,
             "margin": finite_or_none(r.margin), "age": finite_or_none(r.age),
             "flags": r.flags, "flags_text": r.flags_text,
             "tracking": finite_or_none(r.tracking), "tracking_text": r.tracking_text,
             "out_of_limits": bool((r.flags or 0) & FLAG_OUT_OF_LIMITS)} for r in console.rows]
    history, commands = console.history, console.commands
    plots = {p.name: {"samples": len(history.buffers[p.name]),
                      "total": history.buffers[p.name].total,
                      "span": history.buffers[p.name].span(),
                      "drawn_points": p.points, "drawn_span": p.drawn,
                      "command_samples": len(commands.buffers[p.name]),
                      "command_total": commands.buffers[p.name].total,
                      "command_span": commands.buffers[p.name].span(),
                      "command_drawn_points": p.command_points,
                      "commanded_text": p.commanded_text,
                      "y_range": list(p.y_range), "limits": list(p.limits)}
             for p in console.plots.plots}
    camera = console.camera
    batch = console.batch
    banner = console.banner
    return {
        "time": console.clock(),
        # when what it reports was put on the screen: the last tick, not this write (up
        # to SELF_REPORT_PERIOD_MS later, more when the Qt loop is busy)
        "shown_at": console.ticked_at,
        "uptime_s": time.monotonic() - console.started,
        "ticks": console.ticks,
        "tick_rate_hz": console.tick_rate.rate(),
        "mean_tick_ms": 1000.0 * console.tick_seconds / console.ticks if console.ticks else None,
        "tick_ms_by_part": console.part_times.mean_ms(console.ticks),
        "plot_paints": console.paints.count,
        "plot_paint_rate_hz": console.paint_rate.rate(),
        "plot_refresh_rate_hz": console.plot_refresh_rate.rate(),
        "link": None if console.status is None else dict(console.status._asdict()),
        "silent_parts": silent_parts(banner),
        "watched": list(console.watched),
        "clearance_badge": badge(banner.clearance_shown, banner.clearance),
        "health_messages": 0 if batch is None else batch.health_received,
        "help_line": console.help_text,
        "joint_rate": None if batch is None else batch.joint_rate,
        "commands_dropped": getattr(console.bridge, "commands_dropped", None),
        "columns": list(table_model.COLUMNS),
        "rows": rows,
        "plots": plots,
        "follow_live": console.plots.follow,
        "x_range": list(console.plots.x_range()),
        "origin": console.plots.origin,
        "history": {"capacity": history.buffers[console.names[0]].capacity,
                    "nbytes": history.nbytes,
                    "command_capacity": commands.buffers[console.names[0]].capacity,
                    "command_nbytes": commands.nbytes},
        "camera": {"shown": camera.has_image(), "error": camera.error,
                   "width": None if camera.image is None else camera.image.width(),
                   "height": None if camera.image is None else camera.image.height()},
        "rviz": {"embedded": console.rviz.frame is not None, "error": console.rviz.error,
                 "panels_visible": console.rviz.panels_visible()},
        "geometry": {"window": geometry_of(console), "banner": geometry_of(console.banner),
                     "rviz": geometry_of(console.rviz.render_widget()),
                     "plots": geometry_of(console.plots.plot_area()),
                     "table": geometry_of(console.table),
                     "camera": geometry_of(console.camera)},
    }


def write(path, data):
    """data as JSON into path, through a temporary file and one rename (safe_files)."""
    safe_files.replace_file(path, json.dumps(data, indent=1, allow_nan=False, default=str))
