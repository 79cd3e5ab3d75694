#!/usr/bin/env python3
"""nutate — writes the C program of tests/test_null_args.sh: every function the public headers
declare (NT_API, taken from include/nutate/*.h, so a new function is covered without anyone
adding it), called once with NULL in each of its pointer arguments and once with NULL in all of
them, each call in a forked child.

    tests/null_args.py INCLUDE_DIR OUT.c

The other pointer arguments point to a zeroed buffer (an empty string, a zeroed struct, an
out-pointer holding NULL), the other values are zero; each call runs twice, with the integer
arguments (sizes, counts, indices) 0 and then 4, so a size that guards nothing is tried too; a handle of an opaque type (typedef
struct nt_x nt_x; with no body in the headers) and a FILE * are NULL in every call, since no
zeroed memory is a valid one. A child that dies of a signal or hangs is a failure; so is an
nt_result function that returns NT_OK with NULL in a pointer argument its header does not
allow to be NULL (the rule: "err may be NULL" everywhere; other optional pointers are named in
the declaration's comment with "NULL").
"""
import importlib.machinery
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
check_headers = importlib.machinery.SourceFileLoader(
    "check_headers", os.path.join(here, "..", "scripts", "check-headers")).load_module()

DECL = re.compile(r"\bNT_API\s+(?!extern\b)([^;{}]*?)\b(nt_[a-z0-9_]+)\s*\(([^;{}]*?)\)\s*(?:__attribute__\s*\(\(.*?\)\))?\s*;", re.S)


INTEGERS = {"int", "size_t", "long", "long long", "unsigned", "unsigned int", "int64_t", "uint64_t", "int32_t",
            "uint32_t", "uint8_t", "ptrdiff_t"}


def split_params(params):
    out, depth, cur = [], 0, ""
    for c in params:
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        if c == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
        else:
            cur += c
    if cur.strip():
        out.append(cur.strip())
    return out


def param_type(p):
    """(type, is_pointer) of a parameter declaration 'const nt_x *name' or 'double y[16]'."""
    p = " ".join(p.split())
    m = re.match(r"(.*?)([A-Za-z_][A-Za-z0-9_]*)\s*\[[^\]]*\]$", p)
    if m:
        return m.group(1).strip() + " *", True, m.group(2)
    m = re.match(r"(.*?)([A-Za-z_][A-Za-z0-9_]*)$", p)
    t, name = (m.group(1).strip(), m.group(2)) if m else (p, "")
    if not t:  # an unnamed parameter: the whole is the type
        t, name = p, ""
    return t, t.endswith("*"), name


def main():
    inc, out = sys.argv[1], sys.argv[2]
    texts = {}
    for name in sorted(os.listdir(inc)):
        if name.endswith(".h"):
            with open(os.path.join(inc, name), encoding="utf-8") as f:
                texts[name] = f.read()
    alltext = "\n".join(texts.values())
    opaque = {m.group(2) for m in re.finditer(r"typedef struct (\w+) (\w+);", alltext)
              if not re.search(r"struct %s\s*\{" % m.group(1), alltext)}
    opaque.add("FILE")
    funcs = []
    for hname, text in texts.items():
        code = check_headers.blank_comments(text)
        for m in DECL.finditer(code):
            ret, fname, params = " ".join(m.group(1).split()), m.group(2), m.group(3)
            # the comment lines right above the declaration, and its own line's tail
            start = text.rfind("\n\n", 0, m.start()) + 1
            end = text.find("\n", m.end())
            doc = text[start:end if end >= 0 else len(text)]
            ps = [] if params.strip() in ("void", "") else split_params(params)
            variadic = bool(ps) and ps[-1] == "..."
            if variadic:
                ps = ps[:-1]
            args = [param_type(p) for p in ps]
            funcs.append((hname, ret, fname, args, variadic, doc))

    w = []
    w.append('/* Written by tests/null_args.py from include/nutate/*.h: do not edit. */')
    w.append('#include <stdarg.h>\n#include <stdio.h>\n#include <string.h>\n#include "nutate/nutate.h"')
    w.append('extern unsigned char nt_zero[1 << 20];')
    w.append('extern int nt_null_int;')
    w.append('int nt_null_case_count(int f);')
    w.append('int nt_null_call(int f, int which, int *returns_result);')
    w.append('const char *nt_null_name(int f);')
    w.append('const char *nt_null_param(int f, int which);')
    w.append('int nt_null_may_be_ok(int f, int which);')
    w.append('int nt_null_function_count(void);')
    names, cases, params, mayok = [], [], [], []
    for i, (hname, ret, fname, args, variadic, doc) in enumerate(funcs):
        ptrs = [k for k, (t, isptr, n) in enumerate(args) if isptr]
        # which == k < len(ptrs): NULL in pointer ptrs[k]; which == len(ptrs): NULL in all
        ncase = len(ptrs) + 1 if ptrs else 0
        cases.append(ncase)
        names.append(f"{hname}: {fname}")
        pn = [args[k][2] or f"#{k + 1}" for k in ptrs] + ["every pointer"]
        params.append(pn)
        # NT_OK allowed with NULL in: err; a pointer its comment says may be NULL; all of them
        # when only optional ones are pointers.
        ok = []
        for k in ptrs:
            t, _, n = args[k]
            optional = n == "err" or (n and re.search(r"\b%s\b[^.;]*\bNULL\b|NULL[^.;]*\b%s\b" % (re.escape(n), re.escape(n)), doc))
            ok.append(1 if optional else 0)
        ok.append(1 if all(ok) else 0)
        mayok.append(ok)
        body = [f"static int call_{i}(int which, int *returns_result)", "{"]
        body.append("    (void)which;")
        call = []
        for k, (t, isptr, n) in enumerate(args):
            v = f"a{k}"
            if isptr:
                base = re.sub(r"\b(const|volatile|restrict)\b", "", t).replace("*", "").strip()
                if base in opaque or (base.startswith("struct ") and not re.search(r"struct %s\s*\{" % base[7:], alltext)):
                    body.append(f"    {t} {v} = NULL;")
                else:
                    idx = ptrs.index(k)
                    body.append(f"    {t} {v} = (which == {idx} || which == {len(ptrs)}) ? NULL : ({t})(void *)nt_zero;")
            elif re.sub(r"\bconst\b", "", t).strip() in INTEGERS:
                body.append(f"    {t} {v} = ({t})nt_null_int;")
            else:
                body.append(f"    {t} {v};")
                body.append(f"    memset(&{v}, 0, sizeof {v});")
            call.append(v)
        c = f"{fname}({', '.join(call)})"
        if ret == "nt_result":
            body.append(f"    *returns_result = 1;\n    return (int){c};")
        elif ret == "void":
            body.append(f"    *returns_result = 0;\n    {c};\n    return 0;")
        else:
            body.append(f"    *returns_result = 0;\n    (void){c};\n    return 0;")
        body.append("}")
        w.append("\n".join(body))
    w.append("static int (*const calls[])(int, int *) = { " + ", ".join(f"call_{i}" for i in range(len(funcs))) + " };")
    w.append("static const char *const names[] = { " + ", ".join('"%s"' % n for n in names) + " };")
    w.append("static const int cases[] = { " + ", ".join(str(c) for c in cases) + " };")
    w.append("static const char *const *const params[] = { " + ", ".join(
        "(const char *const[]){ " + ", ".join('"%s"' % p for p in pn) + " }" for pn in params) + " };")
    w.append("static const int *const mayok[] = { " + ", ".join(
        "(const int[]){ " + ", ".join(str(x) for x in ok) + " }" for ok in mayok) + " };")
    w.append("int nt_null_function_count(void) { return (int)(sizeof calls / sizeof calls[0]); }")
    w.append("int nt_null_case_count(int f) { return cases[f]; }")
    w.append("int nt_null_call(int f, int which, int *returns_result) { return calls[f](which, returns_result); }")
    w.append("const char *nt_null_name(int f) { return names[f]; }")
    w.append("const char *nt_null_param(int f, int which) { return params[f][which < cases[f] - 1 ? which : cases[f] - 1]; }")
    w.append("int nt_null_may_be_ok(int f, int which) { return mayok[f][which]; }")
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n\n".join(w) + "\n")
    print(f"null_args.py: {len(funcs)} functions, {sum(cases)} calls")


if __name__ == "__main__":
    main()
