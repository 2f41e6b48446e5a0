#!/usr/bin/python3
"""Writes the man page's sub-command sections and the bash completion from orientlab's own --help texts.

Run at build time (cmake/install.cmake) on the freshly built binary, so a new sub-command, option or
representation appears in both without editing this file.
  help_files.py ORIENTLAB MAN_INCLUDE.h2m COMPLETION.bash
  help_files.py --escape-man orientlab.1    (after help2man: non-ASCII as groff's \[uXXXX], so any locale shows it)
"""
import os
import re
import subprocess
import sys


def help_of(exe, *args):
    done = subprocess.run([exe, *args, "--help"], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"help_files.py: `{exe} {' '.join(args)} --help` exited {done.returncode}: {done.stderr}")
    return done.stdout


def sub_commands(top_help):
    """The table of `orientlab --help`: two spaces, a name, spaces, its summary."""
    out = []
    for line in top_help.splitlines():
        m = re.match(r"^  ([a-z][a-z0-9-]*)\s{2,}(\S.*)$", line)
        if m and m.group(1) != "help":
            out.append((m.group(1), m.group(2)))
    return out


def options(text):
    """Every option CLI11 lists, with the value it takes ('' for a flag): `  --from REP REQUIRED ...`."""
    opts = {}
    for line in text.splitlines():
        m = re.match(r"^\s+(?:-\w,\s*)?(--[a-z0-9][a-z0-9-]*)(?:\s+(\S+))?", line)
        if m:
            value = m.group(2) or ""
            # A flag's help text starts after the name: a value name is upper case, TEXT:{a,b} or a path.
            if not re.match(r"^(?:[A-Z][A-Z0-9_:]*|TEXT:\{.*\}|\[.*\]|\{.*\}|[A-Z]+:.*)$", value):
                value = ""
            opts[m.group(1)] = value
    opts.setdefault("--help", "")
    return opts


def rep_names(text):
    """The REP names of the representations table, euler-SEQ expanded (lower and upper case sequences)."""
    block = text.split("Representations (REP):", 1)
    if len(block) < 2:
        return []
    names, seqs = [], []
    for line in block[1].splitlines():
        if line and not line.startswith(" "):
            break
        m = re.match(r"^  ([a-z][a-z-]*[A-Z]*)\s", line)
        if m:
            names.append(m.group(1))
        s = re.search(r"SEQ is one of ([a-z ]+)", line)
        if s:
            seqs = s.group(1).split()
    out = []
    for n in names:
        if n.endswith("-SEQ"):
            out += [n[:-3] + q for q in seqs] + [n[:-3] + q.upper() for q in seqs]
        else:
            out.append(n)
    return out


def values_of(value):
    """The completions of an option's value: its listed choices, REP names, or '' (any / a file)."""
    m = re.search(r"\{([^}]*)\}", value)
    if m:
        return "choices:" + " ".join(v.strip() for v in m.group(1).split(","))
    if value == "REP":
        return "rep"
    # A path (CLI11 calls strings TEXT); numbers and named values (METHOD, SEQ) get no completion.
    return "file" if value.startswith("TEXT") else ""


def man_text_line(line):
    """A line of --help as roff text: backslashes and hyphens escaped, and a leading '.' or "'" (roff's two
    control characters) made plain text with the zero-width \\&."""
    line = line.replace("\\", "\\\\").replace("-", "\\-")
    return "\\&" + line if line.startswith((".", "'")) else line


def man_include(subs, helps):
    lines = ["[SUB-COMMANDS]"]
    for name, summary in subs:
        lines += [".SS " + name, summary, ".PP", ".nf"]
        lines += [man_text_line(l) for l in helps[name].rstrip().splitlines()]
        lines += [".fi"]
    lines += ["[FILES]",
              ".TP", ".I <exe dir>/../lib/orientlab/", "the loadable modules: orientlab-gl.so (the window, render, golden) and the OpenImageIO plugin orientlab-image.so",
              ".TP", ".I <exe dir>/../share/orientlab/scenes/", "example scene files (the golden-image scenes)",
              ".TP", ".I ~/.config/orientlab/settings.json", "the interactive demo's settings"]
    return "\n".join(lines) + "\n"


def completion(subs, helps, reps):
    names = " ".join(n for n, _ in subs)
    cases = []
    for name, _ in subs:
        opts = options(helps[name])
        values = [f"      {o}) _orientlab_value '{values_of(v)}'; return ;;" for o, v in opts.items() if values_of(v)]
        cases.append(f"    {name})\n      case \"$prev\" in\n" + "\n".join(values) +
                     ("\n" if values else "") + "      esac\n"
                     f"      words='{' '.join(opts)}' ;;")
    return f"""# bash completion for orientlab, generated from its --help texts at build time (packaging/help_files.py).
_orientlab_value() {{
  case "$1" in
    choices:*) COMPREPLY=($(compgen -W "${{1#choices:}}" -- "$cur")) ;;
    rep) COMPREPLY=($(compgen -W "{' '.join(reps)}" -- "$cur")) ;;
    file) COMPREPLY=($(compgen -f -- "$cur")) ;;
    *) COMPREPLY=() ;;
  esac
}}

_orientlab() {{
  local cur prev words
  cur="${{COMP_WORDS[COMP_CWORD]}}"
  prev="${{COMP_WORDS[COMP_CWORD-1]}}"
  if [ "$COMP_CWORD" -eq 1 ]; then
    COMPREPLY=($(compgen -W "{names} help --help --version" -- "$cur"))
    return
  fi
  case "${{COMP_WORDS[1]}}" in
{chr(10).join(cases)}
    *) words='' ;;
  esac
  COMPREPLY=($(compgen -W "$words" -- "$cur"))
}}
complete -F _orientlab orientlab
"""


def write(path, text):
    """Whole or not at all: a temporary beside it, then renamed."""
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def escape_man(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    write(path, "".join(c if ord(c) < 128 else f"\\[u{ord(c):04X}]" for c in text))


def main():
    if sys.argv[1] == "--escape-man":
        escape_man(sys.argv[2])
        return
    exe, man_out, completion_out = sys.argv[1:4]
    subs = sub_commands(help_of(exe))
    if not subs:
        sys.exit("help_files.py: `orientlab --help` lists no sub-commands")
    helps = {name: help_of(exe, name) for name, _ in subs}
    reps = sorted({r for text in helps.values() for r in rep_names(text)})
    write(man_out, man_include(subs, helps))
    write(completion_out, completion(subs, helps, reps))


if __name__ == "__main__":
    main()
