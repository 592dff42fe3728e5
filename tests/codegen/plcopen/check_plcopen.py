#!/usr/bin/env python3
"""Round-trip checks of `stc --plcopen-xml` (PLCopen TC6 XML 2.01).

  check_plcopen.py roundtrip --stc STC --xml OUT.xml --work DIR FILES...
      OUT.xml is the export of FILES. Checks, in order:
      1. declarations: an independent scan of FILES (its own tokenizer, not stc) lists every data
         type, POU (with each VAR block and variable), global variable list, configuration,
         resource, task and program instance; each must be in the XML with the same name, kind,
         type, initial value, address, attributes and trailing comment (as <documentation>),
         and the XML must hold nothing else;
      2. reconstruction: the XML alone is turned back into ST (types, GVLs, POUs with their
         interfaces and bodies, configurations) and `stc --check` must accept it;
      3. fidelity: `stc --fmt` of FILES and of the reconstruction must print the same data types,
         POUs and global variable lists token for token (configurations: the same lines, since
         program instances are grouped by task in the XML), and each POU body in the XML must be
         exactly the body of the original POU in the canonical layout.
  check_plcopen.py escaping --stc STC --work DIR [--xmllint XMLLINT --schema XSD]
      Exports a generated project full of XML-hostile text (markup characters, ]]>, control
      characters, CR LF, invalid UTF-8 in comments) and checks the result is well-formed, valid
      and keeps the string literals.
Only the standard library is used (xml.etree for the XML).
"""
import argparse
import difflib
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

NS = {"ppx": "http://www.plcopen.org/xml/tc6_0201", "xhtml": "http://www.w3.org/1999/xhtml",
      "dp": "urn:deltaplc:stc"}
GVL_DATA = "http://www.3s-software.com/plcopenxml/globalvars"
ELEMENTARY = {"BOOL", "BYTE", "WORD", "DWORD", "LWORD", "SINT", "INT", "DINT", "LINT", "USINT", "UINT",
              "UDINT", "ULINT", "REAL", "LREAL", "TIME", "DATE", "DT", "TOD"}
UNSIGNED = {"USINT", "UINT", "UDINT", "ULINT"}
SECTION_TAGS = {"VAR": "localVars", "VAR_TEMP": "tempVars", "VAR_INPUT": "inputVars",
                "VAR_OUTPUT": "outputVars", "VAR_IN_OUT": "inOutVars", "VAR_EXTERNAL": "externalVars",
                "VAR_GLOBAL": "globalVars", "VAR_ACCESS": "accessVars"}
TAG_SECTIONS = {v: k for k, v in SECTION_TAGS.items()}
POU_KINDS = {"FUNCTION": "function", "FUNCTION_BLOCK": "functionBlock", "PROGRAM": "program"}


def q(tag):
    pfx, name = tag.split(":")
    return "{%s}%s" % (NS[pfx], name)


def local(tag):
    return tag.rsplit("}", 1)[-1]


# ============================================================================ ST tokenizer
class Tok:
    __slots__ = ("kind", "text", "line", "col", "value")

    def __init__(self, kind, text, line, col, value=None):
        self.kind, self.text, self.line, self.col, self.value = kind, text, line, col, value

    @property
    def up(self):
        return self.text.upper() if self.kind == "id" else self.text

    def __repr__(self):
        return "%s@%d:%d" % (self.text, self.line, self.col)


TOKEN_RE = re.compile(r"""
   (?P<typed>[A-Za-z_]\w*\#(?:\d+\#[0-9A-Za-z_]+|[-+]?[0-9A-Za-z_.]+(?:[eE][-+]?\d+)?))
  |(?P<based>\d+\#[0-9A-Za-z_]+)
  |(?P<num>\d[\d_]*(?:\.\d[\d_]*)?(?:[eE][-+]?\d+)?)
  |(?P<id>[A-Za-z_]\w*)
  |(?P<addr>%[A-Za-z]+[0-9.*]*)
  |(?P<punct>:=|=>|\.\.|<=|>=|<>|\*\*|[()\[\],;:.+\-*/=<>&\#^])
""", re.X)

STRING_ESCAPES = {"$": "$", "'": "'", '"': '"', "L": "\n", "N": "\n", "P": "\f", "R": "\r", "T": "\t"}


def decode_string(body, wide):
    out, i = [], 0
    while i < len(body):
        c = body[i]
        if c == "$" and i + 1 < len(body):
            e = body[i + 1]
            if e.upper() in STRING_ESCAPES:
                out.append(STRING_ESCAPES[e.upper()])
                i += 2
                continue
            n = 4 if wide else 2
            hexpart = body[i + 1:i + 1 + n]
            if re.fullmatch(r"[0-9A-Fa-f]{%d}" % n, hexpart):
                out.append(chr(int(hexpart, 16)))
                i += 1 + n
                continue
        out.append(c)
        i += 1
    return "".join(out)


def tokenize(text, comments=None):
    """Tokens of ST text (comments and pragmas skipped; appended to `comments` as (line, col, text))."""
    toks, i, n = [], 0, len(text)
    line, line_start = 1, 0

    def pos(k):
        return line, k - line_start + 1

    def advance_to(k):
        nonlocal i, line, line_start
        while i < k:
            if text[i] == "\n":
                line += 1
                line_start = i + 1
            i += 1

    while i < n:
        c = text[i]
        if c in " \t\r\n\f\v":
            advance_to(i + 1)
        elif text.startswith("(*", i) or text.startswith("/*", i):
            opener, closer = text[i:i + 2], "*)" if c == "(" else "*/"
            start, depth, k = pos(i), 0, i
            while k < n:
                if text.startswith(opener, k):
                    depth += 1
                    k += 2
                elif text.startswith(closer, k):
                    depth -= 1
                    k += 2
                    if depth == 0:
                        break
                else:
                    k += 1
            if comments is not None:
                comments.append((start[0], start[1], text[i + 2:k - 2]))
            advance_to(k)
        elif text.startswith("//", i):
            k = text.find("\n", i)
            k = n if k < 0 else k
            if comments is not None:
                comments.append((line, i - line_start + 1, text[i + 2:k]))
            advance_to(k)
        elif c == "{":
            depth, k = 0, i
            while k < n:
                depth += text[k] == "{"
                depth -= text[k] == "}"
                k += 1
                if depth == 0:
                    break
            advance_to(k)
        elif c in "'\"":
            k = i + 1
            while k < n and text[k] != c:
                k += 2 if text[k] == "$" else 1
            raw = text[i:k + 1]
            l, co = pos(i)
            toks.append(Tok("str", raw, l, co, decode_string(raw[1:-1], c == '"')))
            advance_to(k + 1)
        else:
            m = TOKEN_RE.match(text, i)
            if not m:
                raise SyntaxError("line %d: unexpected character %r" % (line, c))
            l, co = pos(i)
            toks.append(Tok(m.lastgroup, m.group(), l, co))
            advance_to(m.end())
    return toks


def norm_token(t):
    if t.kind == "id":
        return t.text.upper()
    if t.kind == "str":
        return "S" + t.text[0] + t.value
    if t.kind == "based":
        base, digits = t.text.split("#", 1)
        return str(int(digits.replace("_", ""), int(base)))
    if t.kind == "num":
        if re.fullmatch(r"[\d_]+", t.text):
            return str(int(t.text.replace("_", "")))
        return t.text.upper()
    if t.kind == "typed":
        prefix, rest = t.text.split("#", 1)
        if re.fullmatch(r"\d+#[0-9A-Za-z_]+", rest):
            base, digits = rest.split("#", 1)
            rest = str(int(digits.replace("_", ""), int(base)))
        elif re.fullmatch(r"[\d_]+", rest):
            rest = str(int(rest.replace("_", "")))
        return prefix.upper() + "#" + rest.upper()
    return t.text.upper()


def norm_tokens(toks):
    out = [norm_token(t) for t in toks]
    # STRING(n) is an accepted spelling of STRING[n]
    for k in range(len(out) - 3):
        if out[k] in ("STRING", "WSTRING") and out[k + 1] == "(" and out[k + 3] == ")":
            out[k + 1], out[k + 3] = "[", "]"
    return out


def norm(text):
    return " ".join(norm_tokens(tokenize(text))) if text is not None else None


def join_tokens(toks):
    return " ".join(norm_tokens(toks)) if toks else None


# ============================================================================ independent ST scan
class ScanError(Exception):
    pass


class Scanner:
    """Reads the declarations of ST files (bodies are skipped, not parsed)."""

    def __init__(self):
        self.types, self.pous, self.gvls, self.configs = [], [], [], []
        self.tests = 0

    def scan_file(self, path):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        self.comments = []
        self.t = tokenize(text, self.comments)
        self.i = 0
        self.path = path
        while not self.at_end():
            w = self.peek().up
            if w == "TYPE":
                self.type_block()
            elif w in POU_KINDS:
                self.pou()
            elif w == "VAR_GLOBAL":
                stem = re.sub(r"\W", "_", os.path.splitext(os.path.basename(path))[0])
                self.gvls.append(dict(self.var_block(), file=stem))
            elif w == "CONFIGURATION":
                self.configuration()
            elif w in ("TEST", "SETUP", "TEARDOWN"):
                self.tests += 1
                self.skip_to("END_" + w)
            else:
                self.fail("unexpected %r at top level" % self.peek().text)

    # ---- token helpers
    def at_end(self):
        return self.i >= len(self.t)

    def peek(self, k=0):
        if self.i + k >= len(self.t):
            return Tok("eof", "<end of file>", 0, 0)
        return self.t[self.i + k]

    def next(self):
        tok = self.peek()
        self.i += 1
        return tok

    def is_(self, *words):
        return self.peek().up in words

    def accept(self, *words):
        if self.is_(*words):
            return self.next()
        return None

    def expect(self, word):
        tok = self.next()
        if tok.up != word:
            self.fail("expected %r, found %r" % (word, tok.text), tok)
        return tok

    def ident(self):
        tok = self.next()
        if tok.kind != "id":
            self.fail("expected a name, found %r" % tok.text, tok)
        return tok

    def fail(self, msg, tok=None):
        tok = tok or self.peek()
        raise ScanError("%s:%d:%d: %s" % (self.path, tok.line, tok.col, msg))

    def skip_to(self, word):
        while not self.at_end() and self.peek().up != word:
            self.i += 1
        self.expect(word)

    def balanced(self, open_, close):
        """Tokens from an opening bracket to its match, both included."""
        start, depth = self.i, 0
        while True:
            tok = self.next()
            if tok.kind == "eof":
                self.fail("unbalanced %r" % open_)
            depth += tok.text == open_
            depth -= tok.text == close
            if depth == 0:
                return self.t[start:self.i]

    def until(self, *stops):
        """Tokens up to (not including) a stop token at bracket depth 0."""
        start, depth = self.i, 0
        while not self.at_end():
            tok = self.peek()
            if depth == 0 and tok.up in stops:
                break
            depth += tok.text in "([" and tok.kind == "punct"
            depth -= tok.text in ")]" and tok.kind == "punct"
            self.i += 1
        return self.t[start:self.i]

    def trailing_comments(self, tok):
        return [c for (l, col, c) in self.comments if l == tok.line and col > tok.col]

    # ---- types
    def type_spec(self):
        """Returns (tokens, members or None)."""
        start = self.i
        if self.accept("STRUCT"):
            members = []
            while not self.is_("END_STRUCT"):
                members.extend(self.var_decl())
            self.expect("END_STRUCT")
            return self.t[start:self.i], members
        if self.is_("("):
            self.balanced("(", ")")
        elif self.accept("ARRAY"):
            self.balanced("[", "]")
            self.expect("OF")
            self.type_spec()
        elif self.accept("STRING", "WSTRING"):
            if self.is_("["):
                self.balanced("[", "]")
            elif self.is_("(") and self.peek(1).kind in ("num", "based") and self.peek(2).text == ")":
                self.balanced("(", ")")
        else:
            self.ident()
            if self.is_("("):
                self.balanced("(", ")")
        return self.t[start:self.i], None

    def type_block(self):
        self.expect("TYPE")
        while not self.accept("END_TYPE"):
            name = self.ident()
            self.expect(":")
            toks, members = self.type_spec()
            init = self.until(";") if self.accept(":=") else None
            self.accept(";")
            self.types.append(dict(name=name.text, type=toks, members=members, init=init,
                                   comments=self.trailing_comments(name)))

    # ---- variables
    def var_decl(self):
        names = [self.ident()]
        while self.accept(","):
            names.append(self.ident())
        address = None
        if self.accept("AT"):
            address = self.next().text
        self.expect(":")
        toks, members = self.type_spec()
        init = None
        if self.accept(":="):
            init = self.until(";")
        self.expect(";")
        return [dict(name=n.text, type=toks, members=members, init=init, address=address,
                     comments=self.trailing_comments(n)) for n in names]

    def var_block(self):
        section = self.next().up
        flags = set()
        while self.is_("CONSTANT", "RETAIN", "NON_RETAIN"):
            flags.add(self.next().up)
        variables = []
        while not self.accept("END_VAR"):
            variables.extend(self.var_decl())
        return dict(section=section, flags=flags, vars=variables)

    # ---- POUs
    def pou(self):
        kind = self.next().up
        name = self.ident()
        ret = None
        if kind == "FUNCTION":
            self.expect(":")
            ret, _ = self.type_spec()
        blocks = []
        while self.peek().up in SECTION_TAGS or self.is_("VAR_CONFIG"):
            blocks.append(self.var_block())
        self.skip_to("END_" + kind)
        self.pous.append(dict(name=name.text, kind=kind, ret=ret, blocks=blocks))

    # ---- configurations
    def configuration(self):
        self.expect("CONFIGURATION")
        cfg = dict(name=self.ident().text, globals=[], resources=[])
        while self.is_("VAR_GLOBAL"):
            cfg["globals"].append(self.var_block())
        if self.is_("RESOURCE"):
            while self.accept("RESOURCE"):
                res = dict(name=self.ident().text, on=None, implicit=False)
                if self.accept("ON"):
                    res["on"] = self.ident().text
                self.resource_body(res, "END_RESOURCE")
                self.expect("END_RESOURCE")
                self.accept(";")
                cfg["resources"].append(res)
        else:
            res = dict(name=None, on=None, implicit=True)
            self.resource_body(res, "END_CONFIGURATION")
            cfg["resources"].append(res)
        self.expect("END_CONFIGURATION")
        self.configs.append(cfg)

    def resource_body(self, res, end):
        res.update(globals=[], tasks=[], programs=[])
        while not self.is_(end):
            if self.is_("VAR_GLOBAL"):
                res["globals"].append(self.var_block())
            elif self.accept("TASK"):
                name = self.ident()
                task = dict(name=name.text, INTERVAL=None, PRIORITY=None, SINGLE=None,
                            comments=self.trailing_comments(name))
                self.expect("(")
                while not self.accept(")"):
                    key = self.next().up
                    self.expect(":=")
                    task[key] = join_tokens(self.until(",", ")"))
                    self.accept(",")
                self.expect(";")
                res["tasks"].append(task)
            elif self.accept("PROGRAM"):
                prog = dict(retain=bool(self.accept("RETAIN")), task=None, args=[])
                self.accept("NON_RETAIN")
                name = self.ident()
                prog["name"], prog["comments"] = name.text, self.trailing_comments(name)
                if self.accept("WITH"):
                    prog["task"] = self.ident().text
                self.expect(":")
                prog["type"] = self.ident().text
                if self.accept("("):
                    while not self.accept(")"):
                        negated = bool(self.accept("NOT"))
                        param = self.ident().text
                        direction = "output" if self.next().text == "=>" else "input"
                        prog["args"].append((param.upper(), direction, negated, join_tokens(self.until(",", ")"))))
                        self.accept(",")
                self.expect(";")
                res["programs"].append(prog)
            else:
                self.fail("unexpected %r in a resource" % self.peek().text)


# ============================================================================ XML → ST
def render_type(holder, indent=""):
    """ST text of the data type inside a ppx:dataType element (<type>, <baseType>, <returnType>)."""
    kids = list(holder)
    if len(kids) != 1:
        raise ValueError("a data type element must have exactly one child")
    el = kids[0]
    tag = local(el.tag)
    if tag in ELEMENTARY:
        return tag
    if tag in ("string", "wstring"):
        n = el.get("length")
        return tag.upper() + ("[%s]" % n if n is not None else "")
    if tag == "derived":
        return el.get("name")
    if tag == "array":
        dims = ["%s..%s" % (d.get("lower"), d.get("upper")) for d in el.findall("ppx:dimension", NS)]
        return "ARRAY[%s] OF %s" % (", ".join(dims), render_type(el.find("ppx:baseType", NS), indent))
    if tag == "enum":
        values = []
        for v in el.find("ppx:values", NS).findall("ppx:value", NS):
            values.append(v.get("name") + (" := " + v.get("value") if v.get("value") is not None else ""))
        base = el.find("ppx:baseType", NS)
        text = "(" + ", ".join(values) + ")"
        return (render_type(base) + " " + text) if base is not None else text
    if tag in ("subrangeSigned", "subrangeUnsigned"):
        r = el.find("ppx:range", NS)
        return "%s (%s..%s)" % (render_type(el.find("ppx:baseType", NS)), r.get("lower"), r.get("upper"))
    if tag == "struct":
        lines = ["STRUCT"]
        for v in el.findall("ppx:variable", NS):
            lines.append(indent + "    " + render_variable(v, indent + "    "))
        lines.append(indent + "END_STRUCT")
        return "\n".join(lines)
    raise ValueError("unsupported data type <%s>" % tag)


def render_value(holder):
    """ST text of the value inside a ppx:value element (<initialValue>, arrayValue/structValue items)."""
    el = list(holder)[0]
    tag = local(el.tag)
    if tag == "simpleValue":
        return el.get("value", "")
    if tag == "arrayValue":
        items = []
        for v in el.findall("ppx:value", NS):
            text = render_value(v)
            rep = v.get("repetitionValue")
            items.append("%s(%s)" % (rep, text) if rep is not None else text)
        return "[" + ", ".join(items) + "]"
    if tag == "structValue":
        return "(" + ", ".join("%s := %s" % (v.get("member"), render_value(v))
                               for v in el.findall("ppx:value", NS)) + ")"
    raise ValueError("unsupported value <%s>" % tag)


def render_variable(v, indent=""):
    text = v.get("name")
    if v.get("address"):
        text += " AT " + v.get("address")
    text += " : " + render_type(v.find("ppx:type", NS), indent)
    init = v.find("ppx:initialValue", NS)
    if init is not None:
        text += " := " + render_value(init)
    return text + ";"


def var_list_header(el, keyword):
    head = keyword
    for attr, word in (("constant", "CONSTANT"), ("retain", "RETAIN"), ("nonretain", "NON_RETAIN")):
        if el.get(attr) == "true":
            head += " " + word
    return head


def render_var_list(el, keyword, indent=""):
    lines = [indent + var_list_header(el, keyword)]
    for v in el.findall("ppx:variable", NS):
        lines.append(indent + "    " + render_variable(v, indent + "    "))
    lines.append(indent + "END_VAR")
    return lines


def body_text(pou):
    p = pou.find("ppx:body/ppx:ST/xhtml:p", NS)
    if p is None:
        raise ValueError("POU %s has no ST body" % pou.get("name"))
    return p.text or ""


def doc_text(el):
    p = el.find("ppx:documentation/xhtml:p", NS)
    return (p.text or "") if p is not None else ""


def dp_data(el, name):
    for d in el.findall("ppx:addData/ppx:data", NS):
        if d.get("name") == "urn:deltaplc:stc:" + name:
            return d[0]
    return None


def gvl_lists(root):
    return [d.find("ppx:globalVars", NS) for d in root.findall("ppx:addData/ppx:data", NS)
            if d.get("name") == GVL_DATA]


def reconstruct(root):
    """The whole project as ST, from the XML alone."""
    out = []
    types = root.findall("ppx:types/ppx:dataTypes/ppx:dataType", NS)
    if types:
        out.append("TYPE")
        for dt in types:
            text = "    %s : %s" % (dt.get("name"), render_type(dt.find("ppx:baseType", NS), "    "))
            init = dt.find("ppx:initialValue", NS)
            if init is not None:
                text += " := " + render_value(init)
            out.append(text + ";")
        out += ["END_TYPE", ""]
    for gl in gvl_lists(root):
        out += render_var_list(gl, "VAR_GLOBAL") + [""]
    for pou in root.findall("ppx:types/ppx:pous/ppx:pou", NS):
        keyword = {v: k for k, v in POU_KINDS.items()}[pou.get("pouType")]
        head = keyword + " " + pou.get("name")
        iface = pou.find("ppx:interface", NS)
        ret = iface.find("ppx:returnType", NS) if iface is not None else None
        if ret is not None:
            head += " : " + render_type(ret)
        out.append(head)
        for vl in (iface if iface is not None else []):
            if local(vl.tag) in TAG_SECTIONS:
                out += render_var_list(vl, TAG_SECTIONS[local(vl.tag)])
        out.append(body_text(pou).rstrip("\n"))
        out += ["END_" + keyword, ""]
    for cfg in root.findall("ppx:instances/ppx:configurations/ppx:configuration", NS):
        out.append("CONFIGURATION " + cfg.get("name"))
        for gl in cfg.findall("ppx:globalVars", NS):
            out += render_var_list(gl, "VAR_GLOBAL", "    ")
        for res in cfg.findall("ppx:resource", NS):
            info = dp_data(res, "resource")
            implicit = info is not None and info.get("implicit") == "true"
            ind = "    " if implicit else "        "
            if not implicit:
                on = info.get("on") if info is not None else None
                out.append("    RESOURCE " + res.get("name") + (" ON " + on if on else ""))
            for gl in res.findall("ppx:globalVars", NS):
                out += render_var_list(gl, "VAR_GLOBAL", ind)
            for task in res.findall("ppx:task", NS):
                params = ["%s := %s" % (k.upper(), task.get(k)) for k in ("single", "interval", "priority")
                          if task.get(k) is not None]
                out.append(ind + "TASK %s(%s);" % (task.get("name"), ", ".join(params)))
            for task, inst in instances_of(res):
                prog = dp_data(inst, "program")
                text = ind + "PROGRAM " + ("RETAIN " if prog is not None and prog.get("retain") == "true" else "")
                text += inst.get("name") + (" WITH " + task if task else "") + " : " + inst.get("typeName")
                conns = prog.findall("dp:connection", NS) if prog is not None else []
                if conns:
                    args = []
                    for c in conns:
                        neg = "NOT " if c.get("negated") == "true" else ""
                        op = " => " if c.get("direction") == "output" else " := "
                        args.append(neg + c.get("parameter") + op + c.get("expression"))
                    text += "(" + ", ".join(args) + ")"
                out.append(text + ";")
            if not implicit:
                out.append("    END_RESOURCE")
        out += ["END_CONFIGURATION", ""]
    return "\n".join(out) + "\n"


def instances_of(res):
    """(task name or None, pouInstance) of a resource, tasks first."""
    result = []
    for task in res.findall("ppx:task", NS):
        result += [(task.get("name"), i) for i in task.findall("ppx:pouInstance", NS)]
    result += [(None, i) for i in res.findall("ppx:pouInstance", NS)]
    return result


# ============================================================================ comparisons
class Report:
    def __init__(self):
        self.errors = []
        self.checked = 0

    def check(self, ok, msg):
        self.checked += 1
        if not ok:
            self.errors.append(msg)
        return ok

    def eq(self, what, expected, actual):
        return self.check(expected == actual, "%s: expected %r, found %r" % (what, expected, actual))


def ws(text):
    return " ".join(text.split())


def compare_variable(rep, where, sv, xv):
    name = sv["name"]
    rep.eq(where + " variable name", name, xv.get("name"))
    what = "%s variable %s" % (where, name)
    if sv["members"] is not None:
        rep.check(False, what + ": inline STRUCT types are not supported by the checker")
        return
    rep.eq(what + " type", join_tokens(sv["type"]), norm(render_type(xv.find("ppx:type", NS))))
    init = xv.find("ppx:initialValue", NS)
    rep.eq(what + " initial value", join_tokens(sv["init"]), norm(render_value(init)) if init is not None else None)
    addr = sv["address"]
    rep.eq(what + " address", addr.upper() if addr else None, (xv.get("address") or "").upper() or None)
    doc = ws(doc_text(xv))
    for c in sv["comments"]:
        rep.check(ws(c) in doc, "%s: comment %r is not in its documentation %r" % (what, ws(c), doc))


def compare_var_list(rep, where, block, el, tag):
    rep.eq(where + " list", tag, local(el.tag))
    for attr, word in (("constant", "CONSTANT"), ("retain", "RETAIN"), ("nonretain", "NON_RETAIN")):
        rep.eq("%s %s attribute %s" % (where, tag, attr), word in block["flags"], el.get(attr) == "true")
    xvars = el.findall("ppx:variable", NS)
    rep.eq(where + " " + tag + " variables", [v["name"] for v in block["vars"]], [v.get("name") for v in xvars])
    for sv, xv in zip(block["vars"], xvars):
        compare_variable(rep, where, sv, xv)


def type_kind(toks):
    """Expected child element of <baseType> for a type as written."""
    words = norm_tokens(toks)
    if words[0] == "STRUCT":
        return "struct"
    if words[0] == "(":
        return "enum"
    if words[0] == "ARRAY":
        return "array"
    if words[0] in ("STRING", "WSTRING"):
        return words[0].lower()
    if len(words) > 1 and words[1] == "(":
        if ".." in words:
            return "subrangeUnsigned" if words[0] in UNSIGNED else "subrangeSigned"
        return "enum"
    return words[0] if words[0] in ELEMENTARY else "derived"


def check_declarations(rep, scan, root):
    pou_names = {p["name"].upper(): p["name"] for p in scan.pous}
    # ---- data types
    xtypes = {dt.get("name"): dt for dt in root.findall("ppx:types/ppx:dataTypes/ppx:dataType", NS)}
    rep.eq("data types", sorted(t["name"] for t in scan.types), sorted(xtypes))
    for st in scan.types:
        dt = xtypes.get(st["name"])
        if dt is None:
            continue
        base = dt.find("ppx:baseType", NS)
        where = "type " + st["name"]
        rep.eq(where + " kind", type_kind(st["type"]), local(list(base)[0].tag))
        init = dt.find("ppx:initialValue", NS)
        rep.eq(where + " initial value", join_tokens(st["init"]), norm(render_value(init)) if init is not None else None)
        if st["members"] is not None:
            xm = base.find("ppx:struct", NS).findall("ppx:variable", NS)
            rep.eq(where + " members", [m["name"] for m in st["members"]], [m.get("name") for m in xm])
            for sm, m in zip(st["members"], xm):
                compare_variable(rep, where, sm, m)
        else:
            rep.eq(where + " type", join_tokens(st["type"]), norm(render_type(base)))
    # ---- POUs
    xpous = {p.get("name"): p for p in root.findall("ppx:types/ppx:pous/ppx:pou", NS)}
    rep.eq("POUs", sorted(p["name"] for p in scan.pous), sorted(xpous))
    for sp in scan.pous:
        xp = xpous.get(sp["name"])
        if xp is None:
            continue
        where = "POU " + sp["name"]
        rep.eq(where + " pouType", POU_KINDS[sp["kind"]], xp.get("pouType"))
        iface = xp.find("ppx:interface", NS)
        ret = iface.find("ppx:returnType", NS)
        rep.eq(where + " return type", join_tokens(sp["ret"]), norm(render_type(ret)) if ret is not None else None)
        lists = [vl for vl in iface if local(vl.tag) in TAG_SECTIONS]
        rep.eq(where + " var blocks", [SECTION_TAGS.get(b["section"]) for b in sp["blocks"]],
               [local(vl.tag) for vl in lists])
        for b, vl in zip(sp["blocks"], lists):
            compare_var_list(rep, where, b, vl, SECTION_TAGS[b["section"]])
        rep.check(xp.find("ppx:body/ppx:ST/xhtml:p", NS) is not None, where + ": no <body><ST><xhtml:p>")
    # ---- global variable lists (project addData)
    xgvls = gvl_lists(root)
    rep.eq("global variable lists", len(scan.gvls), len(xgvls))
    seen = {}
    for sg, xg in zip(scan.gvls, xgvls):
        seen[sg["file"].upper()] = seen.get(sg["file"].upper(), 0) + 1
        n = seen[sg["file"].upper()]
        rep.eq("GVL name", sg["file"] + ("_%d" % n if n > 1 else ""), xg.get("name"))
        compare_var_list(rep, "GVL " + xg.get("name"), sg, xg, "globalVars")
    # ---- configurations
    xcfgs = root.findall("ppx:instances/ppx:configurations/ppx:configuration", NS)
    rep.eq("configurations", [c["name"] for c in scan.configs], [c.get("name") for c in xcfgs])
    for sc, xc in zip(scan.configs, xcfgs):
        where = "configuration " + sc["name"]
        xgl = xc.findall("ppx:globalVars", NS)
        rep.eq(where + " global lists", len(sc["globals"]), len(xgl))
        for b, gl in zip(sc["globals"], xgl):
            compare_var_list(rep, where, b, gl, "globalVars")
        xres = xc.findall("ppx:resource", NS)
        expected_names = [r["name"] if not r["implicit"] else sc["name"] + "_Resource" for r in sc["resources"]]
        rep.eq(where + " resources", expected_names, [r.get("name") for r in xres])
        task_home = {t["name"].upper(): r["name"] for r in sc["resources"] for t in r["tasks"]}
        for sr, xr in zip(sc["resources"], xres):
            rw = "%s resource %s" % (where, xr.get("name"))
            info = dp_data(xr, "resource")
            rep.eq(rw + " ON", sr["on"], info.get("on") if info is not None else None)
            rep.eq(rw + " implicit", sr["implicit"], info is not None and info.get("implicit") == "true")
            xgl = xr.findall("ppx:globalVars", NS)
            rep.eq(rw + " global lists", len(sr["globals"]), len(xgl))
            for b, gl in zip(sr["globals"], xgl):
                compare_var_list(rep, rw, b, gl, "globalVars")
            xtasks = xr.findall("ppx:task", NS)
            rep.eq(rw + " tasks", [t["name"] for t in sr["tasks"]], [t.get("name") for t in xtasks])
            for st, xt in zip(sr["tasks"], xtasks):
                tw = "%s task %s" % (rw, st["name"])
                rep.eq(tw + " interval", st["INTERVAL"], norm(xt.get("interval")))
                rep.eq(tw + " single", st["SINGLE"], norm(xt.get("single")))
                rep.eq(tw + " priority", st["PRIORITY"], xt.get("priority"))
                for c in st["comments"]:
                    rep.check(ws(c) in ws(doc_text(xt)), "%s: comment %r is not in its documentation" % (tw, ws(c)))
            # program instances: under their task (in the resource declaring it), else at resource level
            expected = []
            for r in sc["resources"]:
                for p in r["programs"]:
                    home = task_home.get(p["task"].upper()) if p["task"] else r["name"]
                    if home == sr["name"]:
                        expected.append(p)
            actual = {inst.get("name"): (task, inst) for task, inst in instances_of(xr)}
            rep.eq(rw + " program instances", sorted(p["name"] for p in expected), sorted(actual))
            for p in expected:
                if p["name"] not in actual:
                    continue
                task, inst = actual[p["name"]]
                pw = "%s program %s" % (rw, p["name"])
                rep.eq(pw + " type", pou_names.get(p["type"].upper(), p["type"]), inst.get("typeName"))
                rep.eq(pw + " task", p["task"].upper() if p["task"] else None, task.upper() if task else None)
                for c in p["comments"]:
                    rep.check(ws(c) in ws(doc_text(inst)), "%s: comment %r is not in its documentation" % (pw, ws(c)))
                prog = dp_data(inst, "program")
                rep.eq(pw + " RETAIN", p["retain"], prog is not None and prog.get("retain") == "true")
                conns = prog.findall("dp:connection", NS) if prog is not None else []
                rep.eq(pw + " connections", sorted(p["args"]),
                       sorted((c.get("parameter").upper(), c.get("direction"), c.get("negated") == "true",
                               norm(c.get("expression"))) for c in conns))


# ---- stc --fmt item split
ITEM_START = re.compile(r"^(TYPE|FUNCTION|FUNCTION_BLOCK|PROGRAM|VAR_GLOBAL|CONFIGURATION|TEST|SETUP|TEARDOWN)\b")


def fmt_items(text):
    """{key: text} of the top-level items of `stc --fmt` output."""
    items, cur, key = {}, [], None
    for line in text.splitlines():
        m = ITEM_START.match(line)
        if m and key is None:
            word = m.group(1)
            cur = [line]
            key = word
            continue
        if key is None:
            continue
        cur.append(line)
        end = {"TYPE": "END_TYPE", "VAR_GLOBAL": "END_VAR"}.get(key, "END_" + key)
        if line == end:
            header = cur[0].split()
            if key == "TYPE":
                # one item per declaration (a TYPE block may hold several; the export regroups them)
                decls = []
                for l in cur[1:-1]:
                    if l.startswith("    ") and not l.startswith("     ") or not decls:
                        decls.append([l])
                    else:
                        decls[-1].append(l)
                for d in decls:
                    items[("TYPE", d[0].split()[0].upper())] = "TYPE\n" + "\n".join(d) + "\nEND_TYPE\n"
                name = None
            elif key == "VAR_GLOBAL":
                name = ("GVL", cur[1].split()[0].upper())
            elif key == "CONFIGURATION":
                name = ("CONFIG", header[1].upper())
            elif key in ("TEST", "SETUP", "TEARDOWN"):
                name = None
            else:
                name = ("POU", header[1].upper())
            if name:
                items[name] = "\n".join(cur) + "\n"
            key = None
    return items


def fmt_body(item_text):
    """The body of a POU as printed by `stc --fmt`, at column 0."""
    lines = item_text.splitlines()
    start = 1
    for k, l in enumerate(lines[:-1]):
        if l == "END_VAR":
            start = k + 1
    return "".join(l[4:] + "\n" if l.startswith("    ") else l + "\n" for l in lines[start:-1])


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


def check_fidelity(rep, stc, files, root, recon_path):
    # code only: the XML carries comments as <documentation> of POUs and variables, not in bodies
    orig = run([stc, "--fmt", "--no-comments"] + files)
    rep.check(orig.returncode == 0, "stc --fmt of the sources failed:\n" + orig.stderr)
    back = run([stc, "--fmt", "--no-comments", recon_path])
    rep.check(back.returncode == 0, "stc --fmt of the reconstruction failed:\n" + back.stderr)
    if orig.returncode or back.returncode:
        return
    a, b = fmt_items(orig.stdout), fmt_items(back.stdout)
    rep.eq("printed items", sorted(a), sorted(b))
    for key in sorted(set(a) & set(b)):
        if key[0] == "CONFIG":
            same = sorted(l.strip() for l in a[key].splitlines()) == sorted(l.strip() for l in b[key].splitlines())
        else:
            same = norm(a[key]) == norm(b[key])
        rep.check(same, "%s %s differs after the round trip:\n%s" % (key[0], key[1], "".join(
            difflib.unified_diff(a[key].splitlines(True), b[key].splitlines(True), "sources", "from XML"))))
    for pou in root.findall("ppx:types/ppx:pous/ppx:pou", NS):
        key = ("POU", pou.get("name").upper())
        if key in a:
            expected, actual = fmt_body(a[key]), body_text(pou)
            rep.check(expected == actual, "POU %s: the XML body is not the full body:\n%s" % (pou.get("name"), "".join(
                difflib.unified_diff(expected.splitlines(True), actual.splitlines(True), "source body", "XML body"))))


def roundtrip(args):
    rep = Report()
    root = ET.parse(args.xml).getroot()
    rep.eq("root element", q("ppx:project"), root.tag)
    scan = Scanner()
    for f in args.files:
        scan.scan_file(f)
    check_declarations(rep, scan, root)
    os.makedirs(args.work, exist_ok=True)
    recon_path = os.path.join(args.work, "reconstructed.st")
    with open(recon_path, "w", encoding="utf-8") as f:
        f.write(reconstruct(root))
    res = run([args.stc, "--check", "-Wno-unused", recon_path])
    rep.check(res.returncode == 0, "stc --check rejects the ST rebuilt from the XML (%s):\n%s" % (recon_path, res.stderr))
    check_fidelity(rep, args.stc, args.files, root, recon_path)
    print("%d files: %d data types, %d POUs, %d global variable lists, %d configurations (%d resources, "
          "%d tasks, %d program instances), %d test blocks skipped; %d checks" % (
              len(args.files), len(scan.types), len(scan.pous), len(scan.gvls), len(scan.configs),
              sum(len(c["resources"]) for c in scan.configs),
              sum(len(r["tasks"]) for c in scan.configs for r in c["resources"]),
              sum(len(r["programs"]) for c in scan.configs for r in c["resources"]), scan.tests, rep.checked))
    for e in rep.errors:
        print("FAIL: " + e)
    return 1 if rep.errors else 0


# ============================================================================ escaping
ESCAPING_SOURCE = (
    b"(* Markup in comments: <b>bold</b> & &amp; ]]> -- \"quotes\" 'single' *)\r\n"
    b"(* UTF-8: caf\xc3\xa9 25\xc2\xb0C \xe4\xb8\xad; invalid byte: \xff; control: \x01\x07 *)\r\n"
    b"FUNCTION F_Text : STRING[200]\r\n"
    b"VAR_INPUT\r\n"
    b"    Sel : INT;  (* a < b && c > d ]]> \xc3\xa9 \xfe *)\r\n"
    b"END_VAR\r\n"
    b"VAR\r\n"
    b"    s : STRING[200] := '<init> & \"x\" ]]>';\r\n"
    b"    w : STRING[10] := '$N$R$T$$$'$L$P';\r\n"
    b"END_VAR\r\n"
    b"IF Sel < 1 AND Sel > -1 THEN\r\n"
    b"    s := '<tag attr=\"v\">a & b</tag> ]]> ]]&gt;';\r\n"
    b"ELSIF Sel <> 2 THEN\r\n"
    b"    s := 'caf\xc3\xa9 $00 $7F $FF $0D$0A';\r\n"
    b"END_IF;\r\n"
    b"F_Text := CONCAT(s, w);\r\n"
    b"END_FUNCTION\r\n")


def escaping(args):
    rep = Report()
    os.makedirs(args.work, exist_ok=True)
    src = os.path.join(args.work, "escaping.st")
    out = os.path.join(args.work, "escaping.xml")
    with open(src, "wb") as f:
        f.write(ESCAPING_SOURCE)
    res = run([args.stc, "--plcopen-xml", src, "-o", out])
    if not rep.check(res.returncode == 0, "export failed:\n" + res.stderr):
        print("\n".join("FAIL: " + e for e in rep.errors))
        return 1
    with open(out, "rb") as f:
        data = f.read()
    try:
        data.decode("utf-8")
    except UnicodeDecodeError as e:
        rep.check(False, "the XML is not UTF-8: %s" % e)
    rep.check(not re.search(rb"[\x00-\x08\x0b\x0c\x0e-\x1f]", data), "control characters in the XML")
    root = ET.fromstring(data)
    pou = root.find("ppx:types/ppx:pous/ppx:pou", NS)
    body = body_text(pou)
    fmt = run([args.stc, "--fmt", "--no-comments", src])
    expected = fmt_body(fmt_items(fmt.stdout)[("POU", "F_TEXT")])
    rep.eq("body with XML-hostile string literals", expected, body)
    v = {x.get("name"): x for x in pou.iter(q("ppx:variable"))}
    rep.eq("initial value of s", "'<init> & \"x\" ]]>'", v["s"].find("ppx:initialValue/ppx:simpleValue", NS).get("value"))
    rep.eq("initial value of w", "'$N$R$T$$$'$N$P'", v["w"].find("ppx:initialValue/ppx:simpleValue", NS).get("value"))
    doc = doc_text(v["Sel"])
    rep.check("a < b && c > d ]]> \u00e9 \ufffd" == doc, "documentation of Sel: %r" % doc)
    head = doc_text(pou)
    for part in ("<b>bold</b> & &amp; ]]> --", "caf\u00e9 25\u00b0C \u4e2d; invalid byte: \ufffd; control:"):
        rep.check(part in head, "documentation of F_Text lacks %r: %r" % (part, head))
    if args.xmllint and args.schema:
        res = run([args.xmllint, "--noout", "--schema", args.schema, out])
        rep.check(res.returncode == 0, "xmllint: " + res.stderr)
    print("escaping: %d checks" % rep.checked)
    for e in rep.errors:
        print("FAIL: " + e)
    return 1 if rep.errors else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="mode")
    r = sub.add_parser("roundtrip")
    r.add_argument("--stc", required=True)
    r.add_argument("--xml", required=True)
    r.add_argument("--work", required=True)
    r.add_argument("files", nargs="+")
    e = sub.add_parser("escaping")
    e.add_argument("--stc", required=True)
    e.add_argument("--work", required=True)
    e.add_argument("--xmllint")
    e.add_argument("--schema")
    args = ap.parse_args()
    if args.mode == "roundtrip":
        return roundtrip(args)
    if args.mode == "escaping":
        return escaping(args)
    ap.print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
