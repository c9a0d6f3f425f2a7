#!/usr/bin/python3
"""Checks that every per-source flag set with muscle_emg_source_flags() (CMakeLists.txt; listed
in BUILD/flagged_sources.txt) is on that file's command in BUILD/compile_commands.json, that the
three hot kernels are among them, and that no src/ CMakeLists.txt sets source properties without
TARGET_DIRECTORY (CMake then drops them silently: they apply only to targets of that directory).
Usage: check_source_flags.py BUILD SOURCE"""
import json
import pathlib
import re
import shlex
import sys

build, source = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
failures = []
commands = {}
for entry in json.loads((build / "compile_commands.json").read_text()):
    path = str(pathlib.Path(entry["directory"], entry["file"]).resolve())
    commands[path] = shlex.split(entry["command"]) if "command" in entry else entry["arguments"]

flagged = {}
for line in (build / "flagged_sources.txt").read_text().splitlines():
    if not line.strip():
        continue
    path, flags = line.split("|", 1)
    flagged[str(pathlib.Path(path).resolve())] = [f for f in flags.split(" ") if f]

for kernel in ["src/cell/hodgkin_huxley_1952.cpp", "src/fiber/monodomain_1d.cpp", "src/volume/hexahedral_elements.cpp"]:
    path = str((source / kernel).resolve())
    if path not in flagged:
        failures.append(f"{kernel}: not given the kernel flags (muscle_emg_kernel_source)")
    elif "-O3" not in flagged[path]:
        failures.append(f"{kernel}: flags {flagged[path]} lack -O3")

for path, flags in flagged.items():
    command = commands.get(path)
    if command is None:
        failures.append(f"{path}: not in compile_commands.json")
        continue
    missing = [f for f in flags if f not in command]
    if missing:
        failures.append(f"{path}: flags {missing} are missing from its compile command")

for cmake in sorted((source / "src").rglob("CMakeLists.txt")):
    text = cmake.read_text()
    for m in re.finditer(r"set_source_files_properties\(([^)]*)\)", text):
        if "TARGET_DIRECTORY" not in m.group(1):
            failures.append(f"{cmake.relative_to(source)}: set_source_files_properties without TARGET_DIRECTORY "
                            "(use muscle_emg_source_flags)")

if failures:
    print("source flags: FAILED\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"source flags: {len(flagged)} files carry their flags: "
      + ", ".join(pathlib.Path(p).name for p in flagged))
