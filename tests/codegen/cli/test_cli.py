#!/usr/bin/env python3
"""Command-line tests of stc: --help, --version, usage errors, gcc-style diagnostics with exit status 1
and no output written, unreadable inputs, C++ output, --check, --fmt and `stc test`.

Usage: test_cli.py STC SOURCE_DIR VERSION [unittest arguments, e.g. CliTest.test_help]
Each test method is registered as its own ctest by CMakeLists.txt.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

STC = ""
SOURCE_DIR = ""
VERSION = ""

GOOD = """\
FUNCTION_BLOCK FB_Counter
  VAR_INPUT enable : BOOL; END_VAR
  VAR_OUTPUT count : INT; END_VAR
  IF enable THEN
    count := count + 1;  (* comments are kept by --fmt *)
  END_IF;
END_FUNCTION_BLOCK

PROGRAM P_Main
  VAR c : FB_Counter; n : INT; END_VAR
  c(enable := TRUE);
  n := c.count;
END_PROGRAM
"""

# A test that loops for ever, then one that passes (stc test --timeout).
NEVER_ENDS = """\
TEST 'a test that never ends'
  VAR n : DINT; END_VAR
  WHILE TRUE DO
    n := n + 1;
    IF n > 1000000 THEN n := 0; END_IF;
  END_WHILE;
END_TEST
TEST 'the next test still runs'
  ASSERT_TRUE(TRUE);
END_TEST
"""

# A syntax error: `:=` expected at 3:5.
SYNTAX_ERROR = "PROGRAM P\n  VAR x : INT; END_VAR\n  x = 1;\nEND_PROGRAM\n"
# A semantic error at 3:8.
SEMANTIC_ERROR = "PROGRAM P\n  VAR x : INT; END_VAR\n  x := undefined_name;\nEND_PROGRAM\n"
# A lexical error at 3:10.
LEXICAL_ERROR = "PROGRAM P\n  VAR x : INT; END_VAR\n  x := 1 @ 2;\nEND_PROGRAM\n"

TESTS_MIXED = """\
FUNCTION F_Double : INT
  VAR_INPUT x : INT; END_VAR
  F_Double := x * 2;
END_FUNCTION

TEST 'doubles two'
  ASSERT_EQ(F_Double(2), 4);
END_TEST

TEST 'doubles zero'
  ASSERT_EQ(F_Double(0), 0);
END_TEST

TEST 'deliberately wrong'
  ASSERT_EQ(F_Double(3), 7);
END_TEST
"""

_ST_TOKEN = re.compile(r"""
    (?P<space>\s+)
  | (?P<line>//[^\n]*)
  | (?P<based>\d+\#[0-9A-Fa-f_]+)
  | (?P<num>\d[\d_]*(?:\.\d[\d_]*)?(?:[eE][+-]?\d+)?)
  | (?P<word>[A-Za-z_]\w*\#?)
  | (?P<str>'(?:\$.|[^'$\n])*'|"(?:\$.|[^"$\n])*")
  | (?P<punct>:=|=>|\.\.|\*\*|<=|>=|<>|.)
""", re.X)


def st_tokens(text):
    """Code tokens (key, line, is_word) and comments (text, line, own_line, tokens before it) of ST source.
    Comments (* *) and /* */ nest; pragmas {...} count as comments. Keys normalise what the printer
    normalises: the case of words, numbers by value, & as AND."""
    toks, comments = [], []
    i, line, last_tok_line = 0, 1, 0
    while i < len(text):
        for opener, closer in (("(*", "*)"), ("/*", "*/"), ("{", "}")):
            if text.startswith(opener, i):
                depth, j = 0, i
                while j < len(text):
                    if text.startswith(opener, j):
                        depth, j = depth + 1, j + len(opener)
                    elif text.startswith(closer, j):
                        depth, j = depth - 1, j + len(closer)
                        if depth == 0:
                            break
                    else:
                        j += 1
                comments.append((text[i:j], line, last_tok_line < line, len(toks)))
                line += text.count("\n", i, j)
                i = j
                break
        else:
            m = _ST_TOKEN.match(text, i)
            kind, s = m.lastgroup, m.group()
            if kind == "line":
                comments.append((s.rstrip("\r"), line, last_tok_line < line, len(toks)))
            elif kind != "space":
                if kind == "based":
                    base, digits = s.split("#")
                    key = str(int(digits.replace("_", ""), int(base)))
                elif kind == "num":
                    key = s.replace("_", "")
                    key = repr(float(key)) if ("." in key or "e" in key.lower()) else str(int(key))
                elif kind == "word":
                    key = s.upper()
                else:
                    key = "AND" if s == "&" else s
                toks.append((key, line, kind in ("based", "num", "word", "str") or s == "&"))
                last_tok_line = line
            line += s.count("\n")
            i = m.end()
    return toks, comments


def comment_problems(original, printed):
    """The check of tests/codegen/parser/comment_check.hpp, from the text alone: the same comments in the
    same order; a comment on its own line in the printed text is followed by the token that followed it
    in the original; one after code shares its line with the word just before it in the original (or, if
    that word is not on the line of the token just before the comment, with the word just after it)."""
    ot, oc = st_tokens(original)
    pt, pc = st_tokens(printed)
    if [c[0] for c in oc] != [c[0] for c in pc]:
        return ["comments differ: %d in the original, %d printed" % (len(oc), len(pc))]
    problems = []
    for n, ((text, oline, _, on), (_, pline, p_own, pn)) in enumerate(zip(oc, pc)):
        key = lambda toks, k: toks[k][0] if k < len(toks) else "<eof>"
        ok = p_own and key(ot, on) == key(pt, pn)
        line, trails = pline, not p_own
        if not ok and p_own and n > 0:  # on the line after a trailing // comment
            q = pc[n - 1]
            if q[0].startswith("//") and not q[2] and q[1] + 1 == pline:
                trails, line = True, q[1]
        if not ok and trails:
            near = []
            prev = next((k for k in range(on - 1, -1, -1) if ot[k][2]), None)
            if prev is not None:
                near.append(ot[prev][0])
            if prev is None or ot[prev][1] != ot[on - 1][1]:
                nxt = next((k for k in range(on, len(ot)) if ot[k][2]), None)
                if nxt is not None:
                    near.append(ot[nxt][0])
            ok = any(t[0] in near for t in pt if t[1] == line)
        if not ok:
            problems.append("comment at line %d moved away from its code (printed at line %d): %s"
                            % (oline, pline, text))
    return problems


DIAG = re.compile(r"^(?P<file>[^:\n]+):(?P<line>\d+):(?P<col>\d+): (?P<sev>error|warning): (?P<msg>.*)$", re.M)


class CliTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="stc-cli-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    # ------------------------------------------------------------ helpers
    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def stc(self, *args, cwd=None, timeout=300):
        return subprocess.run([STC, *args], capture_output=True, text=True, cwd=cwd or self.tmp, timeout=timeout)

    def empty_dir(self, name="out"):
        path = os.path.join(self.tmp, name)
        os.makedirs(path)
        return path

    def tree(self, root=None):
        """Every file and directory under root (default: the temp dir), relative."""
        root = root or self.tmp
        out = []
        for dirpath, dirnames, filenames in os.walk(root):
            for n in dirnames + filenames:
                out.append(os.path.relpath(os.path.join(dirpath, n), root))
        return sorted(out)

    def assert_error_and_nothing_written(self, src_name, text, line, col, msg_part):
        src = self.write(src_name, text)
        out = self.empty_dir()
        before = self.tree()
        r = self.stc(src, "-o", out)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stdout, "")
        diags = [m.groupdict() for m in DIAG.finditer(r.stderr)]
        errors = [d for d in diags if d["sev"] == "error"]
        self.assertTrue(errors, r.stderr)
        first = errors[0]
        self.assertEqual(first["file"], src)
        self.assertEqual((int(first["line"]), int(first["col"])), (line, col), r.stderr)
        self.assertIn(msg_part, first["msg"])
        self.assertIn(f"{src}:{line}:{col}: error: ", r.stderr)
        # The source line and a caret under the column follow the message.
        lines = r.stderr.splitlines()
        i = lines.index(next(l for l in lines if l.startswith(f"{src}:{line}:{col}: error:")))
        self.assertEqual(lines[i + 2].index("^"), col, r.stderr)
        self.assertEqual(os.listdir(out), [], "the -o directory must stay empty")
        self.assertEqual(self.tree(), before, "nothing may be written anywhere")
        # A directory that does not exist yet is not created either.
        missing = os.path.join(self.tmp, "not_created")
        r = self.stc(src, "-o", missing)
        self.assertEqual(r.returncode, 1)
        self.assertFalse(os.path.exists(missing))

    # ------------------------------------------------------------ --help, --version, usage
    def test_help(self):
        for flag in ("--help", "-h"):
            r = self.stc(flag)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(r.stdout.startswith("usage: stc "), r.stdout)
            for option in ("-o PATH", "--name", "--namespace", "--check", "--fmt", "--plcopen-xml", "--no-line",
                           "test", "--version"):
                self.assertIn(option, r.stdout)
            self.assertEqual(r.stderr, "")

    def test_help_wins_over_other_arguments(self):
        r = self.stc("no_such_file.st", "--help")
        self.assertEqual(r.returncode, 0)
        self.assertTrue(r.stdout.startswith("usage: stc "))

    def test_version(self):
        r = self.stc("--version")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"^stc \d+\.\d+\.\d+\n$")
        self.assertEqual(r.stdout, f"stc {VERSION}\n")
        self.assertEqual(r.stderr, "")

    def test_no_arguments_is_a_usage_error(self):
        r = self.stc()
        self.assertEqual(r.returncode, 2)
        self.assertTrue(r.stderr.startswith("stc: error: no input files\nusage: stc "), r.stderr)
        self.assertEqual(r.stdout, "")

    def test_unknown_option_is_a_usage_error(self):
        r = self.stc("--bogus", "x.st")
        self.assertEqual(r.returncode, 2)
        self.assertIn("stc: error: unknown option '--bogus'", r.stderr)

    def test_option_without_value_is_a_usage_error(self):
        for opt in ("-o", "--name", "--namespace", "--keep", "--filter"):
            r = self.stc("x.st", opt)
            self.assertEqual(r.returncode, 2, opt)
            self.assertIn("stc: error: ", r.stderr)

    def test_output_dir_is_required(self):
        src = self.write("good.st", GOOD)
        r = self.stc(src)
        self.assertEqual(r.returncode, 2)
        self.assertIn("stc: error: -o is required", r.stderr)
        self.assertEqual(self.tree(), ["good.st"])

    # ------------------------------------------------------------ errors: file:line:col, status 1, no output
    def test_syntax_error(self):
        self.assert_error_and_nothing_written("bad_syntax.st", SYNTAX_ERROR, 3, 5, "expected ':='")

    def test_semantic_error(self):
        self.assert_error_and_nothing_written("bad_sema.st", SEMANTIC_ERROR, 3, 8,
                                              "undeclared identifier 'undefined_name'")

    def test_lexical_error(self):
        self.assert_error_and_nothing_written("bad_lex.st", LEXICAL_ERROR, 3, 10, "invalid character '@'")

    def test_error_in_the_second_of_two_files(self):
        good = self.write("a.st", GOOD)
        bad = self.write("sub/b.st", SEMANTIC_ERROR)
        out = self.empty_dir()
        r = self.stc(good, bad, "-o", out)
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"{bad}:3:8: error: undeclared identifier 'undefined_name'", r.stderr)
        self.assertNotIn(f"{good}:", r.stderr)
        self.assertEqual(os.listdir(out), [])

    def test_every_error_is_reported_sorted_by_position(self):
        src = self.write("many.st", "PROGRAM A\n  x := ;\nEND_PROGRAM\nPROGRAM B\n  VAR i : INT; END_VAR\n"
                                    "  i := j;\n  i := 1.5;\nEND_PROGRAM\n")
        r = self.stc("--check", src)
        self.assertEqual(r.returncode, 1)
        got = [(int(d["line"]), int(d["col"])) for d in (m.groupdict() for m in DIAG.finditer(r.stderr))
               if d["sev"] == "error"]
        self.assertEqual(got, [(2, 8), (6, 8), (7, 8)], r.stderr)

    def test_error_flood_is_capped(self):
        src = self.write("flood.st", "PROGRAM P\n" + "x := ;\n" * 500 + "END_PROGRAM\n")
        r = self.stc("--check", src)
        self.assertEqual(r.returncode, 1)
        self.assertEqual(len(DIAG.findall(r.stderr)), 200)
        self.assertTrue(r.stderr.endswith("stc: too many errors, stopping\n"))

    def test_previous_output_is_left_alone_on_error(self):
        src = self.write("p.st", GOOD)
        out = self.empty_dir()
        self.assertEqual(self.stc(src, "-o", out).returncode, 0)
        before = {n: open(os.path.join(out, n)).read() for n in os.listdir(out)}
        self.write("p.st", SEMANTIC_ERROR)
        r = self.stc(src, "-o", out)
        self.assertEqual(r.returncode, 1)
        after = {n: open(os.path.join(out, n)).read() for n in os.listdir(out)}
        self.assertEqual(before, after)

    # ------------------------------------------------------------ unreadable input
    def test_missing_file(self):
        missing = os.path.join(self.tmp, "missing.st")
        out = self.empty_dir()
        r = self.stc(missing, "-o", out)
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"{missing}: error: cannot read file", r.stderr)
        self.assertEqual(os.listdir(out), [])

    def test_missing_file_next_to_a_good_one(self):
        good = self.write("good.st", GOOD)
        missing = os.path.join(self.tmp, "missing.st")
        r = self.stc("--check", good, missing)
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"{missing}: error: cannot read file", r.stderr)

    def test_file_without_read_permission(self):
        src = self.write("secret.st", GOOD)
        os.chmod(src, 0)
        cmd = [STC, "--check", src]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            # root reads a mode-000 file anyway (CI runs as root): run stc as nobody (util-linux setpriv,
            # essential on Debian), with the directory open to it, so that the permission really is missing
            setpriv = shutil.which("setpriv")
            self.assertIsNotNone(setpriv, "setpriv (util-linux) is needed to drop root for this check")
            os.chmod(self.tmp, 0o755)
            stc = shutil.copy(STC, os.path.join(self.tmp, "stc"))  # reachable whatever the build dir's mode
            cmd = [setpriv, "--reuid=65534", "--regid=65534", "--clear-groups", stc, "--check", src]
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=self.tmp, timeout=60)
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"{src}: error: cannot read file", r.stderr)

    # ------------------------------------------------------------ success paths
    def test_compile_writes_header_and_source(self):
        src = self.write("good.st", GOOD)
        out = os.path.join(self.tmp, "gen", "nested")
        r = self.stc(src, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")
        self.assertEqual(sorted(os.listdir(out)), ["plc.cpp", "plc.hpp"])
        hpp = open(os.path.join(out, "plc.hpp")).read()
        self.assertIn("namespace plc {", hpp)
        self.assertIn("struct FB_Counter {", hpp)
        # `IF enable THEN` is line 4; the assignment in it follows on line 5 without a directive of its own.
        self.assertIn(f'#line 4 "{src}"\n  if (enable) {{\n    count = iec::add<iec::INT>(count, 1);', hpp)
        self.assertEqual(open(os.path.join(out, "plc.cpp")).read(),
                         '// Generated by stc; do not edit.\n#include "plc.hpp"\n')

    def test_name_namespace_and_no_line(self):
        src = self.write("good.st", GOOD)
        out = self.empty_dir()
        r = self.stc(src, "-o", out, "--name", "motion", "--namespace", "ctl", "--no-line")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(os.listdir(out)), ["motion.cpp", "motion.hpp"])
        hpp = open(os.path.join(out, "motion.hpp")).read()
        self.assertIn("namespace ctl {", hpp)
        self.assertNotIn("#line", hpp)

    def test_unchanged_output_is_not_rewritten(self):
        src = self.write("good.st", GOOD)
        out = self.empty_dir()
        self.assertEqual(self.stc(src, "-o", out).returncode, 0)
        stamps = {n: os.stat(os.path.join(out, n)).st_mtime_ns for n in os.listdir(out)}
        os.utime(os.path.join(out, "plc.hpp"), ns=(1, 1))
        os.utime(os.path.join(out, "plc.cpp"), ns=(1, 1))
        self.assertEqual(self.stc(src, "-o", out).returncode, 0)
        self.assertEqual(sorted(os.listdir(out)), sorted(stamps), "no temporary files are left behind")
        for n in stamps:
            self.assertEqual(os.stat(os.path.join(out, n)).st_mtime_ns, 1, n)

    def test_warnings_do_not_fail_the_build(self):
        src = self.write("warn.st", "PROGRAM P\n  VAR spare : INT; END_VAR\nEND_PROGRAM\n")
        out = self.empty_dir()
        r = self.stc(src, "-o", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"{src}:2:7: warning: unused variable 'spare'", r.stderr)
        self.assertEqual(sorted(os.listdir(out)), ["plc.cpp", "plc.hpp"])
        r = self.stc(src, "-o", out, "-Wno-unused")
        self.assertEqual(r.returncode, 0)

    def test_check_writes_nothing(self):
        src = self.write("good.st", GOOD)
        r = self.stc("--check", src)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual((r.stdout, r.stderr), ("", ""))
        self.assertEqual(self.tree(), ["good.st"])
        bad = self.write("bad.st", SEMANTIC_ERROR)
        r = self.stc("--check", bad)
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"{bad}:3:8: error:", r.stderr)

    def test_names_resolve_across_files_in_any_order(self):
        a = self.write("a.st", "PROGRAM P\n  VAR fb : FB_Late; END_VAR\n  fb(x := 1);\nEND_PROGRAM\n")
        b = self.write("b.st", "FUNCTION_BLOCK FB_Late\n  VAR_INPUT x : INT; END_VAR\nEND_FUNCTION_BLOCK\n")
        self.assertEqual(self.stc("--check", a, b).returncode, 0)
        self.assertEqual(self.stc("--check", b, a).returncode, 0)

    # ------------------------------------------------------------ --fmt
    def test_fmt_prints_the_canonical_layout(self):
        src = self.write("good.st", GOOD)
        r = self.stc("--fmt", src)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")
        self.assertTrue(r.stdout.startswith("FUNCTION_BLOCK FB_Counter\nVAR_INPUT\n    enable : BOOL;\nEND_VAR\n"),
                        r.stdout)
        self.assertIn("    IF enable THEN\n        count := count + 1;  (* comments are kept by --fmt *)\n    END_IF;\n",
                      r.stdout)
        # The output is itself valid and a fixed point.
        again = self.write("again.st", r.stdout)
        r2 = self.stc("--fmt", again)
        self.assertEqual(r2.returncode, 0, r2.stderr)
        self.assertEqual(r2.stdout, r.stdout)
        self.assertEqual(self.stc("--check", again).returncode, 0)

    def test_fmt_to_a_full_disk_fails_with_a_message(self):  # issue 14: the output was lost, exit 0
        src = self.write("good.st", GOOD)
        with open("/dev/full", "w") as full:
            r = subprocess.run([STC, "--fmt", src], stdout=full, stderr=subprocess.PIPE, text=True, timeout=60)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("stc: error: cannot write to standard output", r.stderr)

    def test_fmt_of_every_repository_file_is_a_fixed_point(self):
        roots = [os.path.join(SOURCE_DIR, d) for d in ("tests/st/exec", "st_lib", "tests/st_lib", "plc")]
        files = sorted(os.path.join(dp, f) for root in roots if os.path.isdir(root)
                       for dp, _, fs in os.walk(root) for f in fs if f.endswith(".st"))
        self.assertGreater(len(files), 20)
        for path in files:
            with self.subTest(path=path):
                r = self.stc("--fmt", path)
                self.assertEqual(r.returncode, 0, r.stderr)
                printed = self.write("printed.st", r.stdout)
                r2 = self.stc("--fmt", printed)
                self.assertEqual(r2.returncode, 0, r2.stderr)
                self.assertEqual(r2.stdout, r.stdout)
                # Every comment of the original survives, in order, next to the same code.
                with open(path, encoding="utf-8") as f:
                    self.assertEqual(comment_problems(f.read(), r.stdout), [])

    def test_fmt_keeps_comments_in_place(self):
        src = self.write("c.st", "(* header *)\nFUNCTION_BLOCK FB\nVAR_INPUT\n  v : LREAL; (* m/s *)\n"
                                 "  ok : BOOL; (* - *)\nEND_VAR\n// lead\nIF ok THEN x := f(1, (* mid *)\n 2);\n"
                                 "(* end of then *)\nEND_IF;\nEND_FUNCTION_BLOCK\n")
        r = self.stc("--fmt", src)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, "(* header *)\nFUNCTION_BLOCK FB\nVAR_INPUT\n    v : LREAL;  (* m/s *)\n"
                                   "    ok : BOOL;  (* - *)\nEND_VAR\n    // lead\n    IF ok THEN\n"
                                   "        x := f(1, 2);  (* mid *)\n        (* end of then *)\n    END_IF;\n"
                                   "END_FUNCTION_BLOCK\n\n")
        with open(src, encoding="utf-8") as f:
            self.assertEqual(comment_problems(f.read(), r.stdout), [])
        # The check can fail: a unit comment moved to the other variable, a comment lost.
        moved = r.stdout.replace("  (* m/s *)", "").replace("BOOL;  (* - *)", "BOOL;  (* - *) (* m/s *)")
        self.assertTrue(comment_problems(r.stdout, moved))
        self.assertTrue(comment_problems(r.stdout, r.stdout.replace("(* mid *)", "")))

    def test_fmt_no_comments_prints_the_bare_code(self):
        src = self.write("n.st", "(* header *)\nFUNCTION F : INT\nVAR_INPUT\n  v : INT; (* m *)\nEND_VAR\n"
                                 "// lead\nF := v; {pragma}\nEND_FUNCTION\n")
        r = self.stc("--fmt", "--no-comments", src)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, "FUNCTION F : INT\nVAR_INPUT\n    v : INT;\nEND_VAR\n    F := v;\nEND_FUNCTION\n\n")
        r = self.stc("--no-comments", src)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--no-comments needs --fmt", r.stderr)

    def test_fmt_of_an_unterminated_comment(self):
        src = self.write("bad.st", "PROGRAM P\n  (* never closed\nEND_PROGRAM\n")
        r = self.stc("--fmt", src)
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stdout, "")
        self.assertIn(f"{src}:2:3: error: unterminated comment", r.stderr)

    def test_fmt_keeps_test_blocks(self):
        src = self.write("t.st", TESTS_MIXED)
        r = self.stc("--fmt", src)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("TEST 'doubles two'\n    ASSERT_EQ(F_Double(2), 4);\nEND_TEST\n", r.stdout)

    def test_fmt_of_a_malformed_file(self):
        src = self.write("bad.st", SYNTAX_ERROR)
        r = self.stc("--fmt", src)
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stdout, "")
        self.assertIn(f"{src}:3:5: error: expected ':='", r.stderr)

    def test_fmt_does_not_check_semantics(self):
        src = self.write("sema.st", SEMANTIC_ERROR)
        r = self.stc("--fmt", src)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("x := undefined_name;", r.stdout)

    # ------------------------------------------------------------ stc test
    def test_stc_test_prints_the_summary(self):
        path = os.path.join(SOURCE_DIR, "tests/st/exec/loops_test.st")
        n = sum(1 for line in open(path) if re.match(r"^TEST '", line))
        self.assertGreater(n, 0)
        r = self.stc("test", path)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertRegex(r.stdout, r"(?m)^\d+ passed, \d+ failed$")
        self.assertIn(f"{n} passed, 0 failed\n", r.stdout)

    def test_stc_test_reports_failures(self):
        src = self.write("mixed_test.st", TESTS_MIXED)
        r = self.stc("test", src)
        self.assertEqual(r.returncode, 1)
        self.assertTrue(r.stdout.endswith("2 passed, 1 failed\n"), r.stdout)
        self.assertIn("deliberately wrong", r.stdout)
        self.assertIn(f"{src}:15:", r.stdout)

    def test_stc_test_filter_and_keep(self):
        src = self.write("mixed_test.st", TESTS_MIXED)
        keep = os.path.join(self.tmp, "kept")
        r = self.stc("test", src, "--filter", "doubles", "--keep", keep)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertTrue(r.stdout.endswith("2 passed, 0 failed\n"), r.stdout)
        for name in ("project.hpp", "project.cpp", "project_tests.cpp"):
            self.assertTrue(os.path.isfile(os.path.join(keep, name)), name)

    def test_stc_test_time_limit_fails_a_test_that_never_ends(self):
        src = self.write("loop_test.st", NEVER_ENDS)
        r = self.stc("test", src, "--timeout", "0.5")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(f"{src}:1: failure in test 'a test that never ends': it ran longer than the time limit "
                      "of 0.5 s of CPU time (stc test --timeout SECONDS)", r.stdout)
        self.assertTrue(r.stdout.endswith("1 passed, 1 failed\n"), r.stdout)  # the next test still ran

    def test_stc_test_timeout_option_is_checked(self):
        src = self.write("loop_test.st", NEVER_ENDS)
        for bad in ("-1", "abc", "nan", "1e9", ""):
            r = self.stc("test", src, "--timeout", bad)
            self.assertEqual(r.returncode, 2, bad)
            self.assertIn("--timeout needs a number of seconds", r.stderr)

    def test_warnings_are_capped_per_kind(self):
        decls = "".join(f"    v{i} : INT;\n" for i in range(100000))
        src = self.write("many.st", "PROGRAM P\n  VAR\n" + decls + "  END_VAR\nEND_PROGRAM\n")
        r = self.stc("--check", src)
        self.assertEqual(r.returncode, 0)
        self.assertEqual(r.stderr.count(": warning: unused variable"), 50)
        self.assertTrue(r.stderr.endswith("stc: 99950 more warnings 'unused variable ...' not shown (100000 in all)\n"),
                        r.stderr[-300:])

    def test_a_long_source_line_is_cut_around_the_column(self):
        line = "x := 1; " * 70000 + "x := nowhere; " + "x := 2; " * 70000  # about 1 MB
        src = self.write("long.st", "PROGRAM P\n  VAR x : DINT; END_VAR\n" + line + "\nEND_PROGRAM\n")
        r = self.stc("--check", src)
        self.assertEqual(r.returncode, 1)
        self.assertLess(len(r.stderr), 1000, r.stderr[:400])
        msg, shown, caret = r.stderr.splitlines()[:3]
        self.assertRegex(msg, r"long.st:3:\d+: error: undeclared identifier 'nowhere'")
        self.assertTrue(shown.startswith(" ...") and shown.endswith("..."), shown)
        self.assertEqual(shown[caret.index("^"):caret.index("^") + 7], "nowhere")

    def test_stc_test_without_tests(self):
        src = self.write("good.st", GOOD)
        r = self.stc("test", src)
        self.assertEqual(r.returncode, 1)
        self.assertIn("stc: error: no TEST blocks in the given files", r.stderr)

    def test_stc_test_with_a_compile_error(self):
        src = self.write("bad_test.st", "TEST 't'\n  ASSERT_EQ(nothing, 1);\nEND_TEST\n")
        r = self.stc("test", src)
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"{src}:2:13: error: undeclared identifier 'nothing'", r.stderr)
        self.assertNotIn("passed", r.stdout)


def main():
    global STC, SOURCE_DIR, VERSION
    if len(sys.argv) < 4:
        print(__doc__)
        return 2
    STC, SOURCE_DIR, VERSION = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    if os.sep in STC:  # the tests run in temporary directories
        STC = os.path.abspath(STC)
    prog = unittest.main(argv=[sys.argv[0], "-v", *sys.argv[4:]], exit=False)
    result = prog.result
    if not result.wasSuccessful() or result.testsRun == 0:
        return 1
    return 77 if len(result.skipped) == result.testsRun else 0  # 77: ctest's SKIP_RETURN_CODE


if __name__ == "__main__":
    sys.exit(main())
