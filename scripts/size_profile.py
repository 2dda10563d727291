#!/usr/bin/env python3
"""Where the wasm's bytes go, after wasm-opt, by part of the app: scripts/size-profile runs it on a
build whose function names were kept (wasm-bindgen --keep-debug, wasm-opt -g).

Each function body is put in one group by its name (LTO inlines a caller's closures into the
generic framework function that calls them, so "Leptos" holds some of the page's own code);
each group's bodies are gzipped together, on their own, so the groups' gzip sizes add up to a
little more than the whole module's. The data segments are split into text (runs of at least
six printable bytes: markup, labels, messages, file paths) and the rest (tables, constants).
"""

import re
import sys
import zlib
from collections import defaultdict

# (group, pattern of the demangled name's start), first match wins.
GROUPS = [
    ("page components (src/ui, main)", r"[<&\s]*rocket_sim(::ui::|_app::)"),
    ("scenario files (serde derives)", r"[<&\s]*rocket_sim_core::[a-z_:]*_::<impl serde"),
    ("simulation core (src/sim)", r"[<&\s]*rocket_sim_core::"),
    ("shared links (share, miniz_oxide, base64)", r"[<&\s]*(rocket_sim::share|miniz_oxide|base64)::"),
    ("charts (src/chart, plotters)", r"[<&\s]*(rocket_sim::chart|plotters|plotters_backend)::"),
    ("tools (src/analysis, rand)", r"[<&\s]*(rocket_sim::analysis|rand|rand_core|rand_pcg|rand_distr)::"),
    ("the rest of src (controls, csv, compare, ...)", r"[<&\s]*rocket_sim::"),
    ("JSON (serde_json, serde, zmij)", r"[<&\s]*(serde_json|serde_core|serde|zmij)::"),
    (
        "Leptos and the web bindings",
        r"[<&\s]*(tachys|reactive_graph|leptos\w*|js_sys|web_sys|wasm_bindgen\w*|futures\w*|"
        r"any_spawner|send_wrapper|or_poisoned|throw_error|slotmap|either_of|guardian|oco_ref|"
        r"next_tuple|hydration_context|console_error_panic_hook|wasm_streams|indexmap)|__wbg",
    ),
    ("Rust's std (core, alloc, dlmalloc, libm)", r"[<&\s]*(core|alloc|std|dlmalloc|compiler_builtins|libm|hashbrown)"),
]


def group_of(name):
    """The group of a function: by the path it starts with, else (for `<T as Trait>::f` and
    the like) by the first path in it that names a group."""
    for group, pattern in GROUPS:
        if re.match(pattern, name):
            return group
    for start in re.finditer(r"(?<=[<&\s(])[a-z_]\w*::", name):
        for group, pattern in GROUPS:
            if re.match(pattern, name[start.start() :]):
                return group
    return "unnamed" if name == "?" else "other"


def leb(data, i):
    """An unsigned LEB128 at `i`, and the index after it."""
    value, shift = 0, 0
    while True:
        byte = data[i]
        i += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if byte < 0x80:
            return value, i


def sections(module):
    """The module's (id, payload) sections."""
    i = 8
    while i < len(module):
        section_id = module[i]
        size, i = leb(module, i + 1)
        yield section_id, module[i : i + size]
        i += size


def imported_functions(payload):
    """How many of the import section's entries are functions (they come first in the index)."""
    count, i = leb(payload, 0)
    functions = 0
    for _ in range(count):
        for _ in range(2):  # module and field names
            length, i = leb(payload, i)
            i += length
        kind = payload[i]
        i += 1
        if kind == 0:  # function: type index
            _, i = leb(payload, i)
            functions += 1
        elif kind == 1:  # table: reftype, limits
            flags, i = leb(payload, i + 1)
            _, i = leb(payload, i)
            if flags & 1:
                _, i = leb(payload, i)
        elif kind == 2:  # memory: limits
            flags, i = leb(payload, i)
            _, i = leb(payload, i)
            if flags & 1:
                _, i = leb(payload, i)
        else:  # global: valtype, mutability
            i += 2
    return functions


def function_names(payload):
    """Function index → name, from the "name" custom section's payload (after its own name)."""
    names, i = {}, 0
    while i < len(payload):
        sub, i = payload[i], i + 1
        size, i = leb(payload, i)
        end = i + size
        if sub == 1:
            count, i = leb(payload, i)
            for _ in range(count):
                index, i = leb(payload, i)
                length, i = leb(payload, i)
                names[index] = payload[i : i + length].decode("utf-8", "replace")
                i += length
        i = end
    return names


def read(path):
    """The function bodies with their names, and the data section's payload."""
    module = open(path, "rb").read()
    imports, bodies, data, names = 0, [], b"", {}
    for section_id, payload in sections(module):
        if section_id == 2:
            imports = imported_functions(payload)
        elif section_id == 10:
            count, i = leb(payload, 0)
            for _ in range(count):
                size, i = leb(payload, i)
                bodies.append(payload[i : i + size])
                i += size
        elif section_id == 11:
            data = payload
        elif section_id == 0:
            length, i = leb(payload, 0)
            if payload[i : i + length] == b"name":
                names = function_names(payload[i + length :])
    named = [(re.sub(r"\[[0-9a-f]{16}\]", "", names.get(imports + k, "?")), b) for k, b in enumerate(bodies)]
    return named, data


def gz(data):
    """Its size deflated at level 9 (gzip -9 adds 18 bytes of header)."""
    return len(zlib.compress(data, 9))


def b(count):
    """A byte count as the README writes it: 12 345 B."""
    return f"{count:,} B".replace(",", " ")


def main(path, top):
    functions, data = read(path)
    groups = defaultdict(list)
    for name, body in functions:
        group = group_of(name)
        groups[group].append(body)
    text = b"".join(re.findall(rb"[\x20-\x7e\xc2-\xf4\x80-\xbf\n]{6,}", data))
    tables = re.sub(rb"[\x20-\x7e\xc2-\xf4\x80-\xbf\n]{6,}", b"", data)
    rows = [(g, len(b"".join(v)), gz(b"".join(v)), len(v)) for g, v in groups.items()]
    rows.sort(key=lambda row: -row[2])
    rows += [("data: text", len(text), gz(text), None), ("data: tables and constants", len(tables), gz(tables), None)]
    code = b"".join(body for _, body in functions)
    print("| part | functions | raw | gzip -9 (on its own) |")
    print("|---|---|---|---|")
    for group, raw, packed, count in rows:
        print(f"| {group} | {'' if count is None else count} | {b(raw)} | {b(packed)} |")
    print(f"| **all code** | {len(functions)} | {b(len(code))} | {b(gz(code))} |")
    print(f"| **all data** | | {b(len(data))} | {b(gz(data))} |")
    print()
    print(f"| largest functions ({top}) | raw | gzip -9 |")
    print("|---|---|---|")
    for name, body in sorted(functions, key=lambda f: -len(f[1]))[:top]:
        short = re.sub(r"::h[0-9a-f]{16}$", "", name).replace("|", "\\|")
        print(f"| `{short[:100]}` | {b(len(body))} | {b(gz(body))} |")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 15)
