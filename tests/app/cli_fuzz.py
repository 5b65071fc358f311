#!/usr/bin/env python3
"""Table-driven CLI fuzz test (issue 16 item 3): no crash on any flag.

Every option that `orogen --help` and each subcommand's `--help` lists, and every parameter of every node type
(from orogen_fuzz_schema, which reads the node registry), is run with absurd, negative, huge, non-numeric and
non-finite values (and path options with nonexistent, unwritable and odd paths). Each run must either work
(exit 0) or fail with exactly one line on stderr and exit 2 -- exit 1 (a runtime error, one line) only for a
path that cannot be read or written. Never a signal, a sanitizer report or a hang (a per-run timeout).

  cli_fuzz.py --orogen BIN --schema-tool BIN --work DIR [--parts generate,analyze,compare,verify,plan,render,editor]
              [--sample] [--jobs N] [--timeout S] [--data DIR]

--sample (the sanitizer tree) keeps one value of each class per option (chosen deterministically from its name);
per numeric parameter its minimum, its maximum and one bad value of a class that rotates with the name (every
class is still run on many parameters); per enum or bool every valid value and one bogus one. Without it every
value of every class is run. Options come from the help text, so a new
option or node parameter is covered without editing this file.
"""
import argparse
import concurrent.futures
import hashlib
import os
import re
import shutil
import subprocess
import sys
import time

# Classes of bad (and edge) values for anything numeric; --sample keeps one value per class.
NUMERIC_CLASSES = {
    "negative": ["-1"],
    "zero": ["0"],
    "huge": ["1e308", "99999999999999999999", "2147483648"],
    "negative-huge": ["-1e308", "-99999999999999999999"],
    "non-finite": ["nan", "inf", "-inf"],
    "non-numeric": ["abc", "", "1x", "0x10", " 1"],
    "denormal": ["1e-320"],
}
# Paths for options that name files or folders (and text parameters).
def path_classes(work, data):
    return {
        "empty": [""],
        # Inside the work folder: --cache DIR creates folders, and nothing may appear outside it.
        "nonexistent-folder": [os.path.join(work, "no-such-folder", "x.png"), os.path.join(work, "no-such-folder", "x.xml")],
        "unwritable": ["/proc/orogen-fuzz.png", "/proc/orogen-fuzz/x.xml"],
        # Never a system location itself: the runs are root in CI, and --cache DIR or an atomic save would write
        # there. The device is a link to /dev/null in the work folder (a save replaces the link, not the device).
        "folder": [work, os.path.join(work, "folder") + "/"],
        "device": [os.path.join(work, "null")],
        "too-long": [os.path.join(work, "x" * 300 + ".png")],
        "not-an-image": [os.path.join(work, "not_an_image.png")],  # a copy: output options write to it
        "odd-name": [os.path.join(work, "odd name ;$x.png"), "-"],
    }

PLAN_OUT = object()  # base("plan")'s --out, a fresh folder in each command line
PATH_WORDS = re.compile(r"(?i)\bfile\b|\bPNG\b|\bPATH\b|\bDIR\b|\bPREFIX\b|\.png|\(\.xml\)|^Also (write|save)")
SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:|==\d+==ERROR")


def pick(values, key):
    """One value of a class, chosen from the key so the sample is the same on every run."""
    h = int(hashlib.sha1(key.encode()).hexdigest(), 16)
    return values[h % len(values)]


def values_of(classes, key, sample):
    out = []
    for name, vals in classes.items():
        out += [(name, pick(vals, key + name))] if sample else [(name, v) for v in vals]
    return out


class Option:
    def __init__(self, names, takes_value, typ, help_text):
        self.names = names            # ["-o", "--output"] or ["project"] for a positional
        self.takes_value = takes_value
        self.type = typ               # CLI11's type text: TEXT, INT, FLOAT, ... ("" for a flag)
        self.help = help_text
        self.positional = not names[0].startswith("-")
        self.path = takes_value and not re.match(r"(INT|UINT|FLOAT|NUMBER)", typ) and bool(PATH_WORDS.search(help_text))

    @property
    def name(self):
        longs = [n for n in self.names if n.startswith("--")]
        return longs[0] if longs else self.names[0]


def parse_help(text):
    """Options and positionals of one CLI11 help text, and its subcommands."""
    options, subcommands = [], []
    section = None
    for line in text.splitlines():
        if re.match(r"^\S.*:$", line):
            section = line[:-1].strip()
            continue
        m = re.match(r"^  (\S.*?)(?:\s{2,}(.*))?$", line)
        if not m or section is None:
            continue
        head, desc = m.group(1), m.group(2) or ""
        if section == "Subcommands":
            subcommands.append(head.split()[0])
            continue
        if section not in ("Options", "Positionals"):
            continue
        tokens = head.split()
        names = tokens[0].split(",")
        typ = " ".join(tokens[1:])
        # "--frames INT:INT in [1 - 1000000]": the type is the first word; "TEXT ..." repeatable.
        takes_value = section == "Positionals" or bool(typ) and not typ.startswith("Excludes") and not typ.startswith("Needs")
        options.append(Option(names, takes_value, typ.split()[0] if typ else "", desc))
    return options, subcommands


def continuation_help(text):
    """CLI11 puts a description on the next line when the option text is long: join them for parse_help."""
    lines = text.splitlines()
    out = []
    for line in lines:
        if out and re.match(r"^ {20,}\S", line) and re.match(r"^  \S", out[-1]):
            out[-1] = out[-1].rstrip() + "  " + line.strip()
        else:
            out.append(line)
    return "\n".join(out)


class Case:
    """One run. names: a usage error (exit 2) must mention one of these (the option, or NODE.KEY)."""
    __slots__ = ("label", "argv", "allow_runtime", "env", "value_class", "names", "must_work")

    def __init__(self, label, argv, allow_runtime, env=None, value_class="", names=(), must_work=False):
        self.label, self.argv, self.allow_runtime, self.env, self.value_class = label, argv, allow_runtime, env, value_class
        self.names, self.must_work = names, must_work


WORK = [None]  # the work folder, the current folder of every run


def run_case(case, timeout):
    t0 = time.monotonic()
    try:
        # In the work folder: relative names (--save-project abc) land there, never in the source tree.
        p = subprocess.run(case.argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=timeout, env=case.env, cwd=WORK[0])
    except subprocess.TimeoutExpired:
        return case, f"hang: still running after {timeout} s", time.monotonic() - t0
    err = p.stderr.decode(errors="replace")
    lines = [l for l in err.splitlines() if l.strip()]
    dt = time.monotonic() - t0
    if p.returncode < 0:
        return case, f"killed by signal {-p.returncode}: {err.strip()[:2000]}", dt
    if SANITIZER.search(err):
        return case, f"sanitizer report (exit {p.returncode}):\n{err.strip()[:4000]}", dt
    if p.returncode == 0:
        return case, None, dt, p.returncode, err
    if case.must_work:
        return case, f"exit {p.returncode}, expected 0 (the starting point of the other runs): {err.strip()[:2000]}", dt
    if p.returncode not in (1, 2):
        return case, f"exit {p.returncode} (allowed: 0, 2{', 1' if case.allow_runtime else ''}): {err.strip()[:2000]}", dt
    if len(lines) != 1:
        return case, f"exit {p.returncode} with {len(lines)} lines on stderr (expected one):\n{err.strip()[:2000]}", dt
    no_display = lines[0].startswith("orogen: no display")
    if p.returncode == 1 and not case.allow_runtime and not no_display:
        return case, f"exit 1 (a runtime error) for a usage error: {lines[0]}", dt
    if not (lines[0].startswith("error: ") or no_display):
        return case, f"exit {p.returncode}, the line does not start with 'error: ': {lines[0]}", dt
    if p.returncode == 2 and case.names and not any(n in lines[0] for n in case.names):
        return case, f"the error does not name {' or '.join(case.names)}: {lines[0]}", dt
    return case, None, dt, p.returncode, err


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orogen", required=True)
    ap.add_argument("--schema-tool", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "data"))
    ap.add_argument("--parts", default="generate,analyze,compare")
    ap.add_argument("--sample", action="store_true")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--list", action="store_true", help="print the cases, run nothing")
    ap.add_argument("--only", help="run only the cases whose label matches this regular expression")
    ap.add_argument("--report", help="write every run's exit code and stderr line here (to read the messages)")
    a = ap.parse_args()
    parts = [p for p in a.parts.split(",") if p]
    work = os.path.abspath(a.work)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    WORK[0] = work
    shutil.copy(os.path.join(a.data, "not_an_image.png"), os.path.join(work, "not_an_image.png"))
    os.makedirs(os.path.join(work, "folder"))
    os.symlink("/dev/null", os.path.join(work, "null"))
    orogen = os.path.abspath(a.orogen)
    env = dict(os.environ)
    env.pop("DISPLAY", None)          # the editor must not open a window: its options are checked parse-level
    env.pop("WAYLAND_DISPLAY", None)
    env["OROGEN_CONFIG_DIR"] = os.path.join(work, "config")
    env.setdefault("VK_ICD_FILENAMES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
    paths = path_classes(work, a.data)
    image = os.path.join(work, "image.png")

    def help_of(args):
        p = subprocess.run([orogen] + args + ["--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env, cwd=work)
        if p.returncode != 0:
            sys.exit(f"cli_fuzz: orogen {' '.join(args)} --help exited {p.returncode}")
        return parse_help(continuation_help(p.stdout.decode()))

    root_options, subcommands = help_of([])
    for p in parts:
        if p != "editor" and p not in subcommands:
            sys.exit(f"cli_fuzz: orogen --help lists no subcommand '{p}' (it lists: {', '.join(subcommands)})")

    # A small heightmap for the image node and for analyze's file input.
    subprocess.run([orogen, "generate", "--preset", "fbm", "--size", "33", "--no-sidecar", "-o", image], check=True, env=env,
                   cwd=work)
    # An export with its sidecar for verify.
    exported = os.path.join(work, "exported.r16")
    subprocess.run([orogen, "generate", "--preset", "fbm", "--size", "33", "-o", exported], check=True, env=env, cwd=work)
    counter = [0]

    def out(ext=".png"):
        counter[0] += 1
        return os.path.join(work, f"out-{counter[0]}{ext}")

    # Every run starts from a command that works; the option under test replaces its own default.
    def base(part):
        if part == "generate":
            return [("--preset", "fbm"), ("--size", "33"), ("-o", out())]
        if part == "render":
            return [("--preset", "fbm"), ("--size", "33"), ("--width", "32"), ("--height", "24"), ("-o", out())]
        if part == "analyze":
            return [("--preset", "fbm"), ("--size", "33")]
        if part == "compare":
            return [("a", "fbm"), ("b", "fbm"), ("--size", "33"), ("--stats", None)]
        if part == "verify":
            return [("file", exported)]
        if part == "plan":  # --out: a new folder for every run (argv), as a plan refuses another plan's folder
            return [("--preset", "fbm"), ("--size", "33"), ("--tiles", "2,2"), ("--runner", "parallel"),
                    ("--out", PLAN_OUT)]
        if part == "editor":
            return [("--preset", "fbm"), ("--size", "33"), ("--frames", "1"), ("--window-width", "320"),
                    ("--window-height", "200")]
        raise ValueError(part)

    def argv(part, pairs):
        args = [] if part == "editor" else [part]
        positionals = [v for k, v in pairs if not k.startswith("-")]
        for k, v in pairs:
            if v is PLAN_OUT:
                counter[0] += 1
                v = os.path.join(work, f"plan-{counter[0]}")
            if k.startswith("-"):
                args += [k] if v is None else [k, v] if not v.startswith("-") or k == "--" else [f"{k}={v}"]
        # "--" keeps values such as "-" or "-1" positional.
        return [orogen] + args + (["--"] + positionals if positionals else [])

    cases = []
    counts = {}
    for part in parts:
        options, _ = help_of([] if part == "editor" else [part])
        n_opts = 0
        for o in options:
            if o.name in ("--help", "-h", "--version"):
                continue
            n_opts += 1
            pairs0 = [(k, v) for k, v in base(part) if k not in o.names]
            if o.name in ("project", "a", "b", "file"):
                pairs0 = [(k, v) for k, v in pairs0 if k != "--preset"]
            if not o.takes_value:
                for label, extra in (("alone", [(o.name, None)]), ("twice", [(o.name, None), (o.name, None)])):
                    cases.append(Case(f"{part} {o.name} ({label})", argv(part, pairs0 + extra), False, env, label, o.names))
                cases.append(Case(f"{part} {o.name}=abc", argv(part, pairs0 + [(f"{o.name}=abc", None)]), False, env,
                                  "non-numeric", o.names))
                continue
            key = f"{part} {o.name}"
            vals = values_of(NUMERIC_CLASSES, key, a.sample)
            if o.path or o.positional:
                vals += values_of(paths, key, a.sample)
            for cls, v in vals:
                pairs = pairs0 + [(o.name, v)]
                if o.positional and part == "compare" and o.name in ("a", "b"):
                    pairs = [(k, v) for k, v in pairs0]
                    pairs.insert(0 if o.name == "a" else 1, (o.name, v))
                    pairs = [p for p in pairs if p[0] in ("a", "b")] + [p for p in pairs if p[0] not in ("a", "b")]
                # compare's --set-a/--set-b errors say "A: --set ...".
                names = o.names + [n[:-2] for n in o.names if re.search(r"-[ab]$", n)]
                if o.positional:
                    names = ["A:", "B:"] if part == "compare" else [v] if v else []
                cases.append(Case(f"{key} {v!r}", argv(part, pairs), o.path or o.positional, env, cls, names))
        counts[part] = n_opts

    # Every parameter of every node type, through --set on a project with that node.
    n_params = n_types = 0
    if "generate" in parts:
        schema_dir = os.path.join(work, "schema")
        p = subprocess.run([os.path.abspath(a.schema_tool), schema_dir, image], stdout=subprocess.PIPE, check=True)
        rows = [l.split("\t") for l in p.stdout.decode().splitlines() if l]
        types = set()
        for typ, project, node, key, ptype, lo, hi, choices in rows:
            n_params += 1
            label = f"{typ}.{key}"
            lo_f, hi_f = float(lo), float(hi)
            if ptype in ("int", "float"):
                classes = dict(NUMERIC_CLASSES)
                classes["minimum"] = [lo]
                classes["maximum"] = [hi]
                classes["below"] = [repr(lo_f - 1.0) if ptype == "int" else repr(lo_f - max(1e-6, abs(lo_f) * 1e-3))]
                classes["above"] = [repr(hi_f + 1.0) if ptype == "int" else repr(hi_f + max(1e-6, abs(hi_f) * 1e-3))]
                if ptype == "int":
                    classes["fraction"] = [repr(lo_f + 0.5)]
                allow_runtime = False
            elif ptype == "bool":
                classes = {"bogus": ["abc", "", "2", "-1", "nan", "1e308"], "valid": ["true", "false"]}
                allow_runtime = False
            elif ptype == "enum":
                names = choices.split("|")
                classes = {"bogus": ["abc", "", "-1", str(len(names)), "99999999999999999999", "nan", "1.5",
                                     names[0].upper() + "x"], "valid": names}
                allow_runtime = False
            else:  # text: paths (image) and strings (rules, points)
                classes = dict(paths)
                classes["odd-text"] = ["=;,[](){}:", "\u00e9\u00e8", "F" * 5000, "1e308", "nan", "-1"]
                allow_runtime = True
            if typ not in types:  # the project itself must work at the node's defaults
                cases.append(Case(f"{typ} at its defaults", [orogen, "generate", project, "-o", out()], False, env,
                                  "default", must_work=True))
            if not a.sample:
                vals = values_of(classes, label, False)
            elif ptype in ("int", "float"):
                # Sanitizer tree: both ends of the range (where a node overflows) and one bad value of a class
                # that rotates with the parameter's name (the parsing is the same code for every parameter).
                others = [c for c in classes if c not in ("minimum", "maximum")]
                cls = pick(others, label)
                vals = [("minimum", lo), ("maximum", hi), (cls, pick(classes[cls], label))]
            elif ptype in ("bool", "enum"):
                vals = [("bogus", pick(classes["bogus"], label))] + [("valid", v) for v in classes["valid"]]
            else:
                vals = values_of(classes, label, True)
            for cls, v in vals:
                cmd = [orogen, "generate", project, "--size", "33", "-o", out(), "--set", f"{node}.{key}={v}"]
                # A limit across parameters (low <= high, duration / time_step) may name the other one: the node then.
                cases.append(Case(f"--set {label}={v!r}", cmd, allow_runtime, env, cls,
                                  [f"{node}.{key}", f"'{key}'", f"node '{node}'"]))
            types.add(typ)
        n_types = len(types)

    if a.only:
        cases = [c for c in cases if re.search(a.only, c.label)]
    if a.list:
        for c in cases:
            print(c.label, "::", " ".join(c.argv))
        return 0
    t0 = time.monotonic()
    failures = []
    slow = []
    report = open(a.report, "w") if a.report else None
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for case, problem, dt, *rest in ex.map(lambda c: run_case(c, a.timeout), cases):
            slow.append((dt, case.label))
            if problem:
                failures.append((case, problem))
            if report:
                rc, err = rest if rest else ("-", problem)
                report.write(f"{case.label}\t{rc}\t{err.strip()}\n".replace("\n\n", "\n"))
    elapsed = time.monotonic() - t0
    for case, problem in failures:
        print(f"FAIL: {case.label}: {problem}\n  command: {' '.join(repr(x) if not x or ' ' in x else x for x in case.argv)}")
    slow.sort(reverse=True)
    print("slowest: " + "; ".join(f"{l} {d:.2f}s" for d, l in slow[:5]))
    print(f"cli_fuzz: {len(cases)} runs in {elapsed:.1f} s ({a.jobs} at a time): options "
          + ", ".join(f"{p} {n}" for p, n in counts.items())
          + (f"; {n_params} parameters of {n_types} node types" if n_types else "")
          + f"; {'one value per class' if a.sample else 'every value'}; {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
