"""IRI written into a network: a byte-for-byte copy with only the ``iri`` params changed.

No netconvert: it would recompute a network of an older SUMO version, and the patched network
would no longer be the baseline the user gets from plain SUMO.
"""

from __future__ import annotations

import gzip
import html
import os
import re
import secrets
import xml.parsers.expat
import zlib
from pathlib import Path

import pandas as pd

from .edges import IRI_KEY, NetworkError, parse_iri
from .iri import check_known

# Edge elements are found and patched as text, over the original bytes.  Networks are
# well-formed XML (checked with expat first), so ``<`` only opens markup; comments,
# CDATA and processing instructions are skipped whole, and attribute values are matched
# inside their quotes, so a ``>`` in one doesn't end a tag.
_ATTRS = rb"""((?:\s+[^\s=/>]+\s*=\s*(?:"[^"]*"|'[^']*'))*)\s*(/?)>"""
_ATTR = re.compile(rb"""\s+([^\s=/>]+)\s*=\s*("[^"]*"|'[^']*')""")
_SKIP = rb"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>|<!DOCTYPE(?:[^\[>]|\[.*?\])*>"
_EDGE_START = re.compile(_SKIP + rb"|<edge(?=[\s/>])" + _ATTRS, re.S)
_BODY_TAG = re.compile(_SKIP + rb"|<(/?)([^\s/>!?]+)" + _ATTRS, re.S)
_WS = b" \t\r\n"


def _attrs(tag: bytes, enc: str) -> dict[str, tuple[str, int, int]]:
    """Attributes of a start tag: name -> (unescaped value, start, end of the raw value)."""
    out = {}
    for m in _ATTR.finditer(tag):
        raw = m.group(2)[1:-1].decode(enc)
        out[m.group(1).decode(enc)] = (html.unescape(raw) if "&" in raw else raw,
                                       m.start(2) + 1, m.end(2) - 1)
    return out


def _newline_indent(data: bytes, pos: int, floor: int) -> bytes:
    """The line break and indentation in front of ``pos`` (not looking back past ``floor``)."""
    seg = data[max(floor, pos - 256):pos]
    ws = seg[len(seg.rstrip(_WS)):]
    k = ws.rfind(b"\n")
    if k < 0:
        return ws
    return ws[k - 1:] if k > 0 and ws[k - 1:k] == b"\r" else ws[k:]


def _edge_splices(data: bytes, tag: re.Match, enc: str, value: bytes):
    """Splices ``(start, end, replacement)`` setting the iri param of the edge ``tag`` opens."""
    start = tag.start()
    param = b'<param key="' + IRI_KEY.encode() + b'" value="' + value + b'"/>'

    def own_body():  # the param on a line of its own, one level in from the edge
        indent = _newline_indent(data, start, 0)
        unit = b"\t" if indent.endswith(b"\t") else b"    "
        return indent + unit + param + indent if b"\n" in indent else param

    if tag.group(2):  # <edge .../>: open it up
        return [(start, tag.end(), data[start:tag.start(2)].rstrip(_WS) + b">" + own_body()
                 + b"</edge>")]
    body_start = pos = tag.end()
    end = data.find(b"</edge", body_start)
    body = data[body_start:end]
    if (end > 0 and data[end + 6:end + 7] in b"> \t\r\n" and b"<" in body
            and b"<param" not in body and b"<!" not in body and b"<?" not in body):
        # the common case, lanes only: the param goes after the last of them, indented alike
        last = body_start + len(body.rstrip(_WS))
        return [(last, last, _newline_indent(data, body_start + body.rfind(b"<"), body_start)
                 + param)]
    depth, children = 0, []  # direct children: [name, start tag match, start, end]
    while True:
        m = _BODY_TAG.search(data, pos)
        if m is None:
            raise NetworkError("edge element without an end tag")
        pos = m.end()
        name = m.group(2)
        if name is None:  # comment, CDATA, PI
            continue
        if m.group(1):  # end tag
            if depth == 0:
                body_end = m.start()
                break
            depth -= 1
            if depth == 0:
                children[-1][3] = m.end()
            continue
        if depth == 0:
            children.append([name, m, m.start(), m.end()])
        if not m.group(4):
            depth += 1
    params = [(c, _attrs(c[1].group(3), enc)) for c in children if c[0] == b"param"]
    own = [(c, a) for c, a in params if a.get("key", ("",))[0] == IRI_KEY]
    if own:  # replace the value of the existing param(s)
        out = []
        for c, a in own:
            m = c[1]
            if "value" in a:
                out.append((m.start(3) + a["value"][1], m.start(3) + a["value"][2], value))
            else:
                out.append((m.start(3) + a["key"][2] + 1, m.start(3) + a["key"][2] + 1,
                            b' value="' + value + b'"'))
        return out
    # SUMO writes <param> children after the <lane>s, sorted by key
    before = {id(c) for c, a in params if a.get("key", ("",))[0] < IRI_KEY}
    anchors = [c for c in children if c[0] == b"lane" or id(c) in before]
    if anchors:
        a = anchors[-1]
        return [(a[3], a[3], _newline_indent(data, a[2], body_start) + param)]
    if children:
        c = children[0]
        return [(c[2], c[2], param + _newline_indent(data, c[2], body_start))]
    return [(body_start, body_end, own_body())]


def _read_net_bytes(path: Path) -> bytes:
    if not path.is_file():
        raise NetworkError(f"{path}: network file not found")
    try:
        with open(path, "rb") as f:
            data = f.read()
        if data[:2] == b"\x1f\x8b":
            data = gzip.decompress(data)
        parser = xml.parsers.expat.ParserCreate()
        parser.Parse(data, True)  # well-formedness only: no handlers, runs at C speed
    except (OSError, EOFError, zlib.error, xml.parsers.expat.ExpatError) as exc:
        raise NetworkError(f"{path}: not a readable SUMO network ({type(exc).__name__}: {exc})") \
            from exc
    return data


def _write_atomically(data: bytes, out_path: Path) -> None:
    """``data`` to ``out_path`` (gzipped if it ends in .gz) through a temp file and a rename."""
    out_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = out_path.with_name(f".{out_path.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp")
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        with open(fd, "wb") as f:
            if out_path.name.endswith(".gz"):
                with gzip.GzipFile(filename=out_path.name[:-3], mode="wb", fileobj=f,
                                   compresslevel=6, mtime=0) as gz:
                    gz.write(data)
            else:
                f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, out_path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def apply_iri(net_path, iri: pd.DataFrame, out_path, source: str = "IRI table") -> Path:
    """Write ``net_path`` with the IRI of ``iri`` (edge_id, iri_m_per_km) to ``out_path``.

    Only the ``<param key="iri" value="…"/>`` of the listed edges changes: an existing one
    gets the new value, else one is added after the edge's lanes.  Every other byte of the
    file is copied as it is.  This is deliberately not netconvert: netconvert recomputes a
    network written by an older SUMO version (internal edges and edge lengths change), so
    the patched network would no longer be the baseline a user gets from plain SUMO.
    ``.gz`` input is read transparently; the output is gzipped if ``out_path`` ends in
    ``.gz``.  It is written atomically (temp file in the same folder, then a rename).
    """
    net_path, out_path = Path(net_path), Path(out_path)
    wanted = {}
    for e, v in zip(iri["edge_id"], iri["iri_m_per_km"]):
        wanted[str(e)] = f"{parse_iri(v, f'{source}, edge {e!r}'):.6g}".encode()
    data = _read_net_bytes(net_path)
    m = re.match(rb"""\s*<\?xml[^>]*?encoding\s*=\s*["']([A-Za-z0-9._-]+)""", data)
    enc = m.group(1).decode() if m else "utf-8"
    known, splices = [], []
    try:
        for m in _EDGE_START.finditer(data):
            raw = m.group(1)
            if raw is None:  # comment, CDATA, PI, DOCTYPE
                continue
            first = _ATTR.match(raw)  # SUMO writes id first, and function only if not normal
            if first and first.group(1) == b"id" and b"function" not in raw:
                eid = first.group(2)[1:-1]
            else:
                attrs = dict(_ATTR.findall(raw))
                if attrs.get(b"function", b'""')[1:-1] or b"id" not in attrs:
                    continue  # internal, crossing, walkingarea, connector: not in edge_table
                eid = attrs[b"id"][1:-1]
            eid = eid.decode(enc)
            eid = html.unescape(eid) if "&" in eid else eid
            known.append(eid)
            if eid in wanted:
                splices += _edge_splices(data, m, enc, wanted[eid])
    except (NetworkError, LookupError, UnicodeDecodeError) as exc:
        raise NetworkError(f"{net_path}: not a readable SUMO network ({exc})") from exc
    check_known(pd.DataFrame({"edge_id": known}), wanted, f"{source} (against {net_path})")
    parts, last = [], 0
    for s, e, r in sorted(splices):
        parts += [data[last:s], r]
        last = e
    parts.append(data[last:])
    _write_atomically(b"".join(parts), out_path)
    return out_path


