#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Namespaces follow folders in rotviz/render: a file of rotviz/render/F/ declares its names in
rotviz::render::F (F = figure, gl, image, vector; nested namespaces keep their place below it:
render::bsp in figure/ becomes render::figure::bsp), and every use of such a name in the project
is qualified by the folder that declares it.

Mechanical and idempotent, so that it can run on a tree it has not seen:
  1. the symbol table: every name declared at namespace scope of rotviz::render (or of
     rotviz::render::F, once moved) in a header of rotviz/render/F/, found by reading the headers;
  2. namespace blocks: `namespace rotviz::render {` in rotviz/render/F/ (and tests/render/F/)
     becomes `namespace rotviz::render::F {`, with its closing comment; a block elsewhere that only
     forward-declares names of folder F moves to rotviz::render::F;
  3. qualified uses: `render::X` / `rotviz::render::X` → `render::F::X` for X declared in F, in code
     and comments;
  4. unqualified uses where rotviz::render was in scope (code inside a rotviz::render namespace of
     another folder, or after `using namespace rotviz::render;`) → `F::X`.
  5. rotviz/render/draw.hpp, the library's one call, keeps the short public spellings
     (rotviz::render::FigureOptions, Image, save_png, …: the names its declarations and its
     example mention) as using-declarations; examples/ and docs/ keep them.

Usage: scripts/dev/namespaces_by_folder.py [--check] [ROOT]   (ROOT: the repository, default .)
--check rewrites nothing and exits 1 when a file would change. Prints what it changed and the
names it could not decide (to be qualified by hand)."""

from __future__ import annotations

import argparse
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

FOLDERS = ("figure", "gl", "image", "vector")
# The folders whose names lived in rotviz::render itself before the move (vector had its own).
MOVED = ("figure", "gl", "image")
CODE_DIRS = ("rotviz", "python", "bench", "tests", "fuzz", "examples")
CODE_EXT = {".hpp", ".cpp", ".h", ".cc", ".inl"}
DOC_DIRS = ("docs",)
DOC_FILES = ("README.md", "CHANGELOG.md")
PUBLIC_HEADER = "rotviz/render/draw.hpp"
ALIAS_MARK = "// Short names for users of draw() (rotviz::render::FigureOptions, …):"

KEYWORDS = set("""alignas alignof and asm auto bool break case catch char char8_t char16_t char32_t class
concept const consteval constexpr constinit const_cast continue co_await co_return co_yield decltype
default delete do double dynamic_cast else enum explicit export extern false float for friend goto if
inline int long mutable namespace new noexcept not nullptr operator or private protected public
register reinterpret_cast requires return short signed sizeof static static_assert static_cast struct
switch template this thread_local throw true try typedef typeid typename union unsigned using virtual
void volatile wchar_t while final override""".split())
# Keywords after which a type or an expression starts (a name there is a use, never a declarator).
BEFORE_USE = set("""const volatile return case throw new else do static inline constexpr consteval
constinit typename friend virtual explicit mutable extern sizeof alignof decltype co_return co_yield
co_await thread_local noexcept requires not and or unsigned signed""".split())


# --- tokens ---------------------------------------------------------------------------------------

@dataclass
class Tok:
    kind: str  # id, num, str, chr, com, pp, op
    text: str
    start: int
    end: int


TOKEN_RE = re.compile(r"""
  (?P<com>//[^\n]*|/\*.*?\*/)
| (?P<raw>(?:u8|u|U|L)?R"(?P<delim>[^()\\\s]{0,16})\()
| (?P<str>(?:u8|u|U|L)?"(?:\\.|[^"\\\n])*")
| (?P<chr>(?:u8|u|U|L)?'(?:\\.|[^'\\\n])+')
| (?P<id>[A-Za-z_]\w*)
| (?P<num>\.?\d(?:[\w.']|[eEpP][+-])*)
| (?P<op>::|->|\.\.\.|[^\s])
| (?P<ws>\s+)
""", re.S | re.X)


def tokenize(text: str) -> list[Tok]:
    toks: list[Tok] = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        if line_start:
            m = re.match(r"[ \t]*#", text[i:i + 200])
            if m:  # a preprocessor line, with its continuations
                j = i
                while True:
                    e = text.find("\n", j)
                    if e < 0:
                        e = n
                        break
                    if text[e - 1] == "\\":
                        j = e + 1
                        continue
                    break
                toks.append(Tok("pp", text[i:e], i, e))
                i = e
                continue
        m = TOKEN_RE.match(text, i)
        kind = m.lastgroup
        if m.group("raw"):
            close = ")" + m.group("delim") + '"'
            e = text.find(close, m.end())
            e = n if e < 0 else e + len(close)
            toks.append(Tok("str", text[i:e], i, e))
            i = e
            line_start = False
            continue
        if kind == "delim":
            kind = "raw"
        if kind != "ws":
            toks.append(Tok(kind, m.group(0), i, m.end()))
            line_start = False
        elif "\n" in m.group(0):
            line_start = True
        i = m.end()
    return toks


def code(toks: list[Tok]) -> list[Tok]:
    return [t for t in toks if t.kind not in ("com", "pp")]


# --- namespace blocks ------------------------------------------------------------------------------

@dataclass
class Block:
    name: str          # "rotviz::render", "" for an anonymous one
    head: tuple        # (start, end) of the name's text in the file
    open: int          # index (in the code tokens) of "{"
    close: int         # index of the matching "}"
    parent: "Block | None" = None
    new_name: str = ""

    def chain(self, new: bool = False) -> str:
        """The full namespace this block opens (nested blocks joined)."""
        own = (self.new_name if new else self.name)
        up = self.parent.chain(new) if self.parent else ""
        if not own:
            return up
        return f"{up}::{own}" if up else own


def blocks_of(ct: list[Tok]) -> tuple[list[Block], list[int]]:
    """Namespace blocks, and for every code token the index of the innermost block around it (-1)."""
    blocks: list[Block] = []
    inner = [-1] * len(ct)
    stack: list[tuple[str, int]] = []  # ("ns", block index) or ("{", -1)
    i = 0
    while i < len(ct):
        t = ct[i]
        inner[i] = next((b for k, b in reversed(stack) if k == "ns"), -1)
        if t.text == "namespace" and (i == 0 or ct[i - 1].text not in ("using",)):
            j = i + 1
            while j < len(ct) and (ct[j].kind == "id" or ct[j].text == "::") and ct[j].text != "inline":
                j += 1
            if j < len(ct) and ct[j].text == "{":
                name = "".join(x.text for x in ct[i + 1:j])
                head = (ct[i + 1].start, ct[j - 1].end) if j > i + 1 else (ct[j].start, ct[j].start)
                parent_idx = next((b for k, b in reversed(stack) if k == "ns"), -1)
                blocks.append(Block(name, head, j, -1, blocks[parent_idx] if parent_idx >= 0 else None))
                for k in range(i + 1, j + 1):
                    inner[k] = parent_idx
                stack.append(("ns", len(blocks) - 1))
                i = j + 1
                continue
        if t.text == "{":
            stack.append(("{", -1))
        elif t.text == "}" and stack:
            kind, b = stack.pop()
            if kind == "ns":
                blocks[b].close = i
        i += 1
    return blocks, inner


# --- declarations at namespace scope ---------------------------------------------------------------

def skip_angles(ct: list[Tok], i: int) -> int:
    """From "<" at i to just after its ">"."""
    depth = 0
    while i < len(ct):
        x = ct[i].text
        if x == "<":
            depth += 1
        elif x == ">":
            depth -= 1
        elif x == ">>":
            depth -= 2
        elif x in ("(", "["):
            i = match(ct, i)
        if depth <= 0:
            return i + 1
        i += 1
    return i


def match(ct: list[Tok], i: int) -> int:
    """Index of the bracket closing the one at i."""
    pairs = {"(": ")", "[": "]", "{": "}"}
    o, c = ct[i].text, pairs[ct[i].text]
    depth = 0
    while i < len(ct):
        if ct[i].text == o:
            depth += 1
        elif ct[i].text == c:
            depth -= 1
            if depth == 0:
                return i
        i += 1
    return len(ct) - 1


@dataclass
class Decl:
    name: str
    kind: str          # type, function, variable, namespace, enumerator
    forward: bool = False


def declarations(ct: list[Tok], lo: int, hi: int) -> list[Decl]:
    """The names declared directly in the namespace scope ct[lo:hi] (nested namespaces: their name)."""
    out: list[Decl] = []
    i = lo
    while i < hi:
        # one statement: up to ";" at depth 0, or a "}" that ends a function or namespace body
        if ct[i].text == ";":
            i += 1
            continue
        if ct[i].text == "namespace":
            j = i + 1
            names = []
            while ct[j].text != "{" and ct[j].text != ";" and ct[j].text != "=":
                if ct[j].kind == "id" and ct[j].text != "inline":
                    names.append(ct[j].text)
                j += 1
            if ct[j].text == "{":
                if names:
                    out.append(Decl(names[0], "namespace"))
                i = match(ct, j) + 1
            else:
                while ct[j].text != ";":
                    j += 1
                i = j + 1
            continue
        if ct[i].text == "extern" and i + 1 < hi and ct[i + 1].kind == "str":
            i += 2
            if ct[i].text == "{":
                out += declarations(ct, i + 1, match(ct, i))
                i = match(ct, i) + 1
            continue
        stmt: list[Tok] = []
        body_end = None
        j = i
        while j < hi:
            x = ct[j].text
            if x == ";":
                break
            if x in ("(", "["):
                k = match(ct, j)
                stmt += ct[j:k + 1]
                j = k + 1
                continue
            if x == "{":
                k = match(ct, j)
                stmt.append(ct[j])
                body_end = k
                head = [t.text for t in stmt]
                if not is_type_or_variable(head):  # a function's body ends the statement
                    j = k
                    break
                j = k + 1
                continue
            stmt.append(ct[j])
            j += 1
        out += decl_of(stmt)
        i = j + 1
    return out


def is_type_or_variable(head: list[str]) -> bool:
    h = strip_template(head)
    if "=" in h:
        return True
    if any(k in h for k in ("struct", "class", "union", "enum")) and "friend" not in h:
        return True
    return "(" not in h  # brace-initialised variable


def strip_template(head: list[str]) -> list[str]:
    while head and head[0] == "template":
        depth, k = 0, 1
        while k < len(head):
            if head[k] == "<":
                depth += 1
            elif head[k] == ">":
                depth -= 1
            elif head[k] == ">>":
                depth -= 2
            k += 1
            if depth <= 0:
                break
        head = head[k:]
    return head


def decl_of(stmt: list[Tok]) -> list[Decl]:
    words = strip_template([t.text for t in stmt])
    if not words:
        return []
    first = words[0]
    if first in ("static_assert", "using") and len(words) > 1 and words[1] == "namespace":
        return []
    if first == "static_assert":
        return []
    if first == "using":
        if len(words) > 2 and words[2] == "=":
            return [Decl(words[1], "type")]
        ids = [w for w in words if re.match(r"[A-Za-z_]\w*$", w)]
        return [Decl(ids[-1], "type")] if ids and ids[-1] not in KEYWORDS else []
    if first == "typedef":
        ids = [w for w in words if re.match(r"[A-Za-z_]\w*$", w) and w not in KEYWORDS]
        return [Decl(ids[-1], "type")] if ids else []
    if first in ("struct", "class", "union", "enum"):
        k = 1
        if first == "enum" and k < len(words) and words[k] in ("class", "struct"):
            k += 1
        while k < len(words) and words[k] in ("[[", "[", "alignas"):
            k += 1
        names = []
        while k < len(words) and (re.match(r"[A-Za-z_]\w*$", words[k]) or words[k] == "::"):
            names.append(words[k])
            k += 1
        if not names or "::" in names:
            return []
        name = names[0] if names[0] not in ("final",) else None
        rest = words[k:]
        forward = not rest or rest[0] == ":" and "{" not in rest
        decls = [Decl(name, "type", forward=forward)] if name else []
        # a variable declared with its type: struct X {...} x;  (rare) — not collected
        if first == "enum" and words[1] not in ("class", "struct") and "{" in rest:
            body = rest[rest.index("{") + 1:]
            expect = True
            for w in body:
                if expect and re.match(r"[A-Za-z_]\w*$", w):
                    decls.append(Decl(w, "enumerator"))
                    expect = False
                elif w == ",":
                    expect = True
        return decls
    # a function or a variable
    depth = 0
    for k, w in enumerate(words):
        if w in ("<",):
            depth += 1
        elif w == ">":
            depth -= 1
        elif w == ">>":
            depth -= 2
        if depth > 0:
            continue
        if w == "(":
            prev = words[k - 1] if k else ""
            if k >= 2 and words[k - 2] == "operator" or prev == "operator":
                return []
            if k >= 2 and words[k - 2] == "::":
                return []  # a definition of something declared elsewhere
            if re.match(r"[A-Za-z_]\w*$", prev) and prev not in KEYWORDS and not prev.isupper():
                return [Decl(prev, "function")]
            return []
        if w in ("=", "{", "[", ";"):
            prev = words[k - 1] if k else ""
            if re.match(r"[A-Za-z_]\w*$", prev) and prev not in KEYWORDS:
                return [Decl(prev, "variable")]
            return []
    prev = words[-1]
    if re.match(r"[A-Za-z_]\w*$", prev) and prev not in KEYWORDS and not prev.isupper():
        return [Decl(prev, "variable")]
    return []


# --- the project ----------------------------------------------------------------------------------

def folder_of(rel: str) -> str | None:
    """The render folder a file belongs to (rotviz/render/F/… or tests/render/F/…), else None."""
    m = re.match(r"(?:rotviz|tests)/render/([a-z_]+)/", rel)
    return m.group(1) if m and m.group(1) in FOLDERS else None


def in_render_namespace(chain: str) -> bool:
    return chain == "rotviz::render" or chain.startswith("rotviz::render::")


def context_of(chain: str) -> str | None:
    """Which names resolve unqualified inside namespace `chain` (new names): "" for rotviz::render
    itself (every folder's names need their folder), F inside rotviz::render::F, None elsewhere."""
    if not in_render_namespace(chain):
        return None
    parts = chain.split("::")
    if len(parts) >= 3 and parts[2] in FOLDERS:
        return parts[2]
    return ""


@dataclass
class Symbols:
    owner: dict[str, set[str]] = field(default_factory=dict)   # name → folders (of MOVED) declaring it
    kind: dict[str, str] = field(default_factory=dict)
    header: dict[str, str] = field(default_factory=dict)       # name → declaring header (first)
    vector: set[str] = field(default_factory=set)              # render::vector's names

    def folder(self, name: str) -> str | None:
        f = self.owner.get(name)
        return next(iter(f)) if f and len(f) == 1 else None


def collect_symbols(root: Path) -> Symbols:
    sy = Symbols()
    for f in sorted((root / "rotviz/render").rglob("*.hpp")):
        rel = f.relative_to(root).as_posix()
        folder = folder_of(rel)
        if folder is None:
            continue
        ct = code(tokenize(f.read_text()))
        blocks, _ = blocks_of(ct)
        for b in blocks:
            chain = b.chain()
            sub = re.match(rf"rotviz::render::(?:{folder}::)?(\w+)$", chain)
            if sub and sub.group(1) not in FOLDERS and folder in MOVED:  # render::bsp in figure/
                sy.owner.setdefault(sub.group(1), set()).add(folder)
                sy.kind.setdefault(sub.group(1), "namespace")
                sy.header.setdefault(sub.group(1), rel)
            if chain not in ("rotviz::render", f"rotviz::render::{folder}"):
                continue
            for d in declarations(ct, b.open + 1, b.close):
                if d.forward:
                    continue
                if folder == "vector":
                    sy.vector.add(d.name)
                    continue
                sy.owner.setdefault(d.name, set()).add(folder)
                sy.kind.setdefault(d.name, d.kind)
                sy.header.setdefault(d.name, rel)
    return sy


def local_names(ct: list[Tok], blocks: list[Block]) -> set[str]:
    """Names a file declares itself at any namespace scope (its helpers shadow the folders'), and
    its variables declared with auto or a template type (a lambda `check` is called like a function)."""
    names: set[str] = set()
    for i, t in enumerate(ct):
        if t.kind != "id" or i == 0 or i + 1 >= len(ct):
            continue
        j = i - 1
        while j > 0 and ct[j].text in ("&", "&&", "*", "const"):
            j -= 1
        if ct[j].text == "auto" or ct[i - 1].text == ">" and ct[i + 1].text in ("=", ";", "{"):
            names.add(t.text)
    top = [(0, len(ct))] + [(b.open + 1, b.close) for b in blocks]
    for lo, hi in top:
        for d in declarations_shallow(ct, lo, hi):
            names.add(d.name)
    return names


def declarations_shallow(ct, lo, hi):
    try:
        return [d for d in declarations(ct, lo, hi) if d.kind != "namespace" and not d.forward]
    except (IndexError, RecursionError):
        return []


@dataclass
class Edit:
    start: int
    end: int
    text: str


@dataclass
class Report:
    changed: list[str] = field(default_factory=list)
    undecided: list[str] = field(default_factory=list)


def new_block_name(block: Block, rel: str, ct: list[Tok], sy: Symbols, report: Report, text: str) -> str:
    """The block's new name (as written, relative to the blocks around it)."""
    name = block.name
    parent = block.parent.chain(True) if block.parent else ""
    full = f"{parent}::{name}" if parent and name else (name or parent)
    if not in_render_namespace(full):
        return name
    parts = full.split("::")
    if len(parts) >= 3 and parts[2] in FOLDERS:
        return name  # already by folder
    folder = folder_of(rel)
    decls = declarations(ct, block.open + 1, block.close)
    if full == "rotviz::render" and decls and all(d.forward for d in decls):
        # forward declarations go to the folder that declares the names
        owners = {sy.folder(d.name) or folder for d in decls}  # a file's own helper: its folder
        if len(owners) == 1 and None not in owners:
            return retarget(name, parent, owners.pop())
        report.undecided.append(f"{rel}:{line_of(text, ct[block.open].start)}: forward declarations of "
                                f"{', '.join(d.name for d in decls)} (folders {sorted(map(str, owners))})")
        return name
    if folder is None:
        return name
    return retarget(name, parent, folder)


def retarget(name: str, parent: str, folder: str) -> str:
    """`name` (opened inside `parent`) moved under rotviz::render::folder."""
    full = f"{parent}::{name}" if parent else name
    rest = full[len("rotviz::render"):]
    new_full = f"rotviz::render::{folder}{rest}"
    return new_full[len(parent) + 2:] if parent else new_full


TEST_MACRO_RE = re.compile(r"(TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P|TYPED_TEST_SUITE|INSTANTIATE_TEST_SUITE_P|"
                           r"FRIEND_TEST)$")
QUALIFIED_RE = re.compile(r"(?<![\w:])((?:::)?(?:rotviz::)?render::)([A-Za-z_]\w*)")


def qualify_text(text: str, sy: Symbols, keep: set[str]) -> str:
    """Rule 3 on plain text (comments, docs): render::X → render::F::X."""
    def sub(m: re.Match) -> str:
        x = m.group(2)
        f = sy.folder(x)
        if f is None or x in keep:
            return m.group(0)
        return f"{m.group(1)}{f}::{x}"
    return QUALIFIED_RE.sub(sub, text)


def rewrite_cpp(text: str, rel: str, sy: Symbols, aliases: set[str], report: Report) -> str:
    toks = tokenize(text)
    ct = code(toks)
    blocks, inner = blocks_of(ct)
    edits: list[Edit] = []
    keep = aliases if rel.startswith("examples/") else set()

    # namespace blocks (2)
    for b in blocks:
        nn = new_block_name(b, rel, ct, sy, report, text)
        b.new_name = nn
        if nn != b.name:
            edits.append(Edit(b.head[0], b.head[1], nn))
            closing_comment(toks, ct[b.close], b, edits, text)

    # a file's own names shadow the folders'
    own = local_names(ct, blocks)
    folder = folder_of(rel)
    using_render_from = None  # index after which `using namespace rotviz::render;` is in effect
    for i, t in enumerate(ct):
        if t.text == "using" and i + 2 < len(ct) and ct[i + 1].text == "namespace":
            j = i + 2
            name = ""
            while j < len(ct) and ct[j].text != ";":
                name += ct[j].text
                j += 1
            if name.lstrip(":") == "rotviz::render" and using_render_from is None:
                using_render_from = j
    using_scope_end = len(ct)
    if using_render_from is not None:
        # the directive holds until the brace scope it sits in closes
        depth = 0
        for k in range(using_render_from, len(ct)):
            if ct[k].text == "{":
                depth += 1
            elif ct[k].text == "}":
                depth -= 1
                if depth < 0:
                    using_scope_end = k
                    break

    # a test macro's suite and test names are names, not uses: TEST(Overlay, Draws)
    names_only: set[int] = set()
    for i, t in enumerate(ct):
        if TEST_MACRO_RE.match(t.text) and i + 1 < len(ct) and ct[i + 1].text == "(":
            arg = 0
            for k in range(i + 2, match(ct, i + 1)):
                if ct[k].text == ",":
                    arg += 1
                elif arg < 2 and ct[k].kind == "id":
                    names_only.add(k)
    for i, t in enumerate(ct):
        if t.kind != "id" or t.text not in sy.owner or i in names_only:
            continue
        b = inner[i]
        chain = blocks[b].chain(True) if b >= 0 else ""
        ctx = context_of(chain)
        if ctx is None and using_render_from is not None and using_render_from < i < using_scope_end:
            ctx = ""
        if ctx is None:
            continue
        prev = ct[i - 1] if i else None
        nxt = ct[i + 1] if i + 1 < len(ct) else None
        if prev is not None and prev.text in ("::", ".", "->", "~", "struct", "class", "enum", "union",
                                              "namespace", "goto", "#"):
            continue
        if t.text in own and not rel.endswith(".hpp") or t.text in own and folder is None:
            continue
        owners = sy.owner[t.text]
        if ctx in owners:
            continue
        kind = sy.kind[t.text]
        if prev is not None and prev.kind == "id" and prev.text not in BEFORE_USE and prev.text not in KEYWORDS - {"operator"}:
            continue  # a declarator: Type name
        if prev is not None and prev.kind == "id" and prev.text in KEYWORDS and prev.text not in BEFORE_USE:
            continue
        if kind == "function" and (nxt is None or nxt.text not in ("(", "<")):
            continue  # only a call is surely the function: a name alone may be a variable
        if kind == "namespace" and (nxt is None or nxt.text != "::"):
            continue
        if len(owners) > 1:
            report.undecided.append(f"{rel}:{line_of(text, t.start)}: {t.text} is declared in {sorted(owners)}")
            continue
        if t.text in own:
            report.undecided.append(f"{rel}:{line_of(text, t.start)}: {t.text} is declared here and in {sorted(owners)}")
            continue
        edits.append(Edit(t.start, t.start, f"{next(iter(owners))}::"))

    # qualified uses in code (3)
    for i, t in enumerate(ct):
        if t.text != "render" or i + 2 >= len(ct) or ct[i + 1].text != "::" or ct[i + 2].kind != "id":
            continue
        if i and ct[i - 1].text == "::" and not (i >= 2 and ct[i - 2].text == "rotviz"):
            continue
        if any(b.head[0] <= t.start < b.head[1] for b in blocks):
            continue  # a namespace's own name: moved with its block
        x = ct[i + 2].text
        f = sy.folder(x)
        if f is None:
            if x in sy.owner:
                report.undecided.append(f"{rel}:{line_of(text, t.start)}: render::{x} is declared in {sorted(sy.owner[x])}")
            continue
        if x in keep:
            continue
        edits.append(Edit(ct[i + 2].start, ct[i + 2].start, f"{f}::"))
    # … and in comments
    for t in toks:
        if t.kind == "com":
            new = qualify_text(t.text, sy, keep | (aliases if rel == PUBLIC_HEADER else set()))
            if new != t.text:
                edits.append(Edit(t.start, t.end, new))

    return realign_comments(text, apply(text, edits))


TRAILING_RE = re.compile(r"(?<=\S)( {2,})(//.*)$")


def realign_comments(old: str, new: str) -> str:
    """Trailing comments back in the column they had: a qualification lengthens the code before
    them, and aligned `///<` columns should stay aligned."""
    a, b = old.split("\n"), new.split("\n")
    if len(a) != len(b):
        return new
    out = []
    for x, y in zip(a, b):
        mx, my = TRAILING_RE.search(x), TRAILING_RE.search(y)
        if x != y and mx and my and mx.group(2) == my.group(2):
            extra = my.start(2) - mx.start(2)
            if 0 < extra <= len(my.group(1)) - 2:
                y = y[:my.start(1)] + " " * (len(my.group(1)) - extra) + y[my.start(2):]
        out.append(y)
    return "\n".join(out)


def closing_comment(toks: list[Tok], close: Tok, b: Block, edits: list[Edit], text: str) -> None:
    """The `// namespace NAME` comment on the line of the block's closing brace follows its name."""
    for t in toks:
        if t.start >= close.end:
            if t.kind == "com" and "\n" not in text[close.end:t.start] and re.match(r"//\s*namespace\b", t.text):
                edits.append(Edit(t.start, t.end, f"// namespace {b.new_name}"))
            return


def line_of(text: str, pos: int) -> int:
    return text.count("\n", 0, pos) + 1


def apply(text: str, edits: list[Edit]) -> str:
    out = text
    last = len(text) + 1
    for e in sorted(set((e.start, e.end, e.text) for e in edits), reverse=True):
        start, end, new = e
        if end > last:
            raise SystemExit(f"overlapping edits at offset {start}: {new!r}")
        out = out[:start] + new + out[end:]
        last = start
    return out


def public_aliases(root: Path, sy: Symbols) -> set[str]:
    """The names of the moved folders that the public header's declarations and its example use."""
    path = root / PUBLIC_HEADER
    if not path.exists():
        return set()
    names = set()
    for t in tokenize(path.read_text()):
        words = re.findall(r"[A-Za-z_]\w*", t.text) if t.kind == "com" else [t.text] if t.kind == "id" else []
        for w in words:
            if sy.folder(w) and (t.kind == "id" or re.search(rf"render::{w}\b", t.text)):
                names.add(w)
    return names


def add_aliases(text: str, names: set[str], sy: Symbols) -> str:
    """using-declarations for the public short names, after the header's namespace opening, and the
    headers that declare them."""
    if not names:
        return text
    lines = [ALIAS_MARK] + [f"using {sy.folder(n)}::{n};" for n in sorted(names, key=lambda n: (sy.folder(n), n))]
    block = "\n".join(lines) + "\n"
    if ALIAS_MARK in text:
        start = text.index(ALIAS_MARK)
        end = start
        for line in text[start:].splitlines(keepends=True):
            if line.startswith(ALIAS_MARK) or line.startswith("using "):
                end += len(line)
            else:
                break
        text = text[:start] + block + text[end:]
    else:
        m = re.search(r"^namespace rotviz::render \{\n\n?", text, re.M)
        if not m:
            return text
        text = text[:m.end()] + block + "\n" + text[m.end():]
    for n in sorted(names):
        inc = f'#include "{sy.header[n]}"'
        if inc not in text:
            incs = list(re.finditer(r'^#include "rotviz/render/[^"]+"\n', text, re.M))
            if incs:
                pos = incs[-1].end()
                text = text[:pos] + inc + "\n" + text[pos:]
    # keep the project's includes sorted
    def sort_run(m: re.Match) -> str:
        return "".join(sorted(set(m.group(0).splitlines(keepends=True))))
    return re.sub(r'(?:^#include "rotviz/[^"]+"\n)+', sort_run, text, flags=re.M)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("root", nargs="?", default=".")
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if a file would change")
    args = ap.parse_args()
    root = Path(args.root).resolve()
    sy = collect_symbols(root)
    aliases = public_aliases(root, sy)
    report = Report()
    files = []
    for d in CODE_DIRS:
        for f in sorted((root / d).rglob("*")):
            if f.is_file() and (f.suffix in CODE_EXT or f.suffix == ".cmake" and "rotviz/render" in f.as_posix()):
                files.append(f)
    for f in files:
        rel = f.relative_to(root).as_posix()
        text = f.read_text()
        if f.suffix == ".cmake":  # embed.cmake writes the shaders' namespace
            folder = folder_of(rel)
            new = re.sub(r"namespace rotviz::render::(?!(?:%s)\b)(\w+)" % "|".join(FOLDERS),
                         rf"namespace rotviz::render::{folder}::\1", text) if folder else text
        else:
            new = rewrite_cpp(text, rel, sy, aliases, report)
            if rel == PUBLIC_HEADER:
                new = add_aliases(new, aliases, sy)
        if new != text:
            report.changed.append(rel)
            if not args.check:
                f.write_text(new)
    for d in DOC_DIRS:
        for f in sorted((root / d).rglob("*.md")):
            text = f.read_text()
            new = qualify_text(text, sy, aliases)
            if new != text:
                report.changed.append(f.relative_to(root).as_posix())
                if not args.check:
                    f.write_text(new)
    for name in DOC_FILES:
        f = root / name
        if f.exists():
            text = f.read_text()
            new = qualify_text(text, sy, aliases) if name != "CHANGELOG.md" else text
            if new != text:
                report.changed.append(name)
                if not args.check:
                    f.write_text(new)
    print(f"{len(sy.owner)} names in {', '.join(MOVED)}; public short names: {', '.join(sorted(aliases)) or '-'}")
    print(f"{'would change' if args.check else 'changed'} {len(report.changed)} files")
    for u in report.undecided:
        print(f"undecided: {u}", file=sys.stderr)
    return 1 if args.check and report.changed else 0


if __name__ == "__main__":
    sys.exit(main())
