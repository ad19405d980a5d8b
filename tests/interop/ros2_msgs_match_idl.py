#!/usr/bin/env python3
"""The ROS 2 package idl/ros2/uavcov_msgs describes the same types as idl/uavcov.idl.

A ROS 2 node reads uavcov's samples (under --ros2-names) with the types the package generates,
so every struct of uavcov.idl must be a message of the package with the same fields, in the same
order, of the same wire types (a field out of step misreads every field after it), with the same
keys; and the package's CMakeLists.txt must build every one of them.

    ros2_msgs_match_idl.py IDL PACKAGE_DIR
"""
import pathlib
import re
import sys

IDL_TYPES = {
    "double": "float64", "float": "float32", "long": "int32", "unsigned long": "uint32",
    "unsigned long long": "uint64", "long long": "int64", "octet": "octet", "boolean": "bool",
    "string": "string",
}
ROS_IDL_TYPES = {
    "double": "float64", "float": "float32", "int32": "int32", "uint32": "uint32",
    "uint64": "uint64", "int64": "int64", "uint8": "octet", "octet": "octet", "boolean": "bool",
    "string": "string",
}
MSG_TYPES = {
    "float64": "float64", "float32": "float32", "int32": "int32", "uint32": "uint32",
    "uint64": "uint64", "int64": "int64", "uint8": "octet", "byte": "octet", "bool": "bool",
    "string": "string",
}
MEMBER = re.compile(r"^(@key\s+)?(.+?)\s+([A-Za-z_][A-Za-z0-9_]*)\s*;$")


def idl_structs(text, basic, scope):
    """{struct name: [(field, type, is_key)]} of an IDL text; `scope` is stripped from names."""
    text = re.sub(r"//[^\n]*", "", text)
    structs = {}
    for name, body in re.findall(r"struct\s+(\w+)\s*\{(.*?)\};", text, re.S):
        fields = []
        for member in filter(None, (m.strip() for m in body.split("\n"))):
            match = MEMBER.match(member)
            if not match:
                raise SystemExit(f"cannot read the member '{member}' of {name}")
            key, type_text, field = match.groups()
            fields.append((field, idl_type(type_text.strip(), basic, scope), bool(key)))
        structs[name] = fields
    return structs


def idl_type(text, basic, scope):
    sequence = re.fullmatch(r"sequence\s*<\s*(.+?)\s*(?:,\s*(\d+)\s*)?>", text)
    if sequence:
        bound = f", {sequence.group(2)}" if sequence.group(2) else ""
        return "sequence<" + idl_type(sequence.group(1), basic, scope) + bound + ">"
    text = re.sub(r"\s+", " ", text)
    if text in basic:
        return basic[text]
    return text[len(scope):] if text.startswith(scope) else text


def msg_fields(path):
    fields = []
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) != 2 or "=" in line.replace("[<=", "["):
            raise SystemExit(f"{path}: cannot read '{line}' (constants and defaults have no IDL twin)")
        type_text, field = parts
        array = re.fullmatch(r"(.+)\[(?:<=(\d+))?\]", type_text)  # T[] or bounded T[<=N]
        base = array.group(1) if array else type_text
        base = MSG_TYPES.get(base, base)
        bound = f", {array.group(2)}" if array and array.group(2) else ""
        fields.append((field, f"sequence<{base}{bound}>" if array else base, False))
    return fields


def main():
    idl_file, package = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    wire = idl_structs(idl_file.read_text(), IDL_TYPES, "")
    ros = {}
    for f in sorted((package / "msg").iterdir()):
        if f.suffix == ".msg":
            ros[f.stem] = msg_fields(f)
        elif f.suffix == ".idl":
            structs = idl_structs(f.read_text(), ROS_IDL_TYPES, "uavcov_msgs::msg::")
            if list(structs) != [f.stem]:
                raise SystemExit(f"{f}: expected exactly the struct {f.stem}, found {list(structs)}")
            ros.update(structs)
    problems = []
    for name in sorted(set(wire) - set(ros)):
        problems.append(f"{name}: in {idl_file} but not in {package}/msg")
    for name in sorted(set(ros) - set(wire)):
        problems.append(f"{name}: in {package}/msg but not in {idl_file}")
    for name in sorted(set(wire) & set(ros)):
        if wire[name] != ros[name]:
            problems.append(f"{name}: fields differ\n  {idl_file}: {wire[name]}\n  {package}: {ros[name]}")
    listed = set(re.findall(r'"msg/(\w+)\.(?:msg|idl)"', (package / "CMakeLists.txt").read_text()))
    for name in sorted(set(ros) - listed):
        problems.append(f"{name}: not in {package}/CMakeLists.txt's rosidl_generate_interfaces")
    for problem in problems:
        print("FAIL:", problem, file=sys.stderr)
    if not problems:
        print(f"{len(wire)} types of {idl_file.name} match {package.name}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
