#!/usr/bin/env python3
"""Applies tsan.supp to ThreadSanitizer report files after the run, symbolizing offline.

    tsan_filter.py SUPPRESSIONS REPORT_FILE...

ThreadSanitizer matches its suppressions against the function, file and module of every
frame, but only of frames it could symbolize in the process. In one CI run its in-process
symbolizer left every frame of one of our libraries as "<null>" (the other libraries of
the same process were symbolized), so a report that the suppressions describe exactly (a
message's boost::shared_ptr released in Debian's uninstrumented nodelet) failed the gate.
This script does the same matching, with the same rules, after symbolizing such frames
with llvm-symbolizer (addr2line when it is missing) from the module path and offset that
the reports carry (stack_trace_format in scripts/sanitize.sh). A report it cannot
symbolize is not suppressed.

Prints every report that is not suppressed, and a summary line on stderr. Exit 0 when
none is left, 1 otherwise, 2 on bad arguments.
"""

import collections
import os
import re
import shutil
import subprocess
import sys

# A frame as stack_trace_format='    #%n %f %S (%m+%o)' prints it: the function (may
# contain spaces), the source location, the module's path and the offset in it.
FRAME = re.compile(r'^\s+#(\d+) (.*) (\S+) \((.+)\+(0x[0-9a-f]+)\)\s*$')
# Report kinds as TSan names them in WARNING lines, and the suppression type of each
# (tsan_suppressions.cpp).
KINDS = {
    'data race': 'race',
    'data race on vptr': 'race',
    'heap-use-after-free': 'race',
    'heap-use-after-free (virtual call vs free)': 'race',
    'lock-order-inversion (potential deadlock)': 'deadlock',
    'thread leak': 'thread',
    'signal-unsafe call inside of a signal': 'signal',
    'signal handler spoils errno': 'signal',
}


def template_regex(template):
    """TSan's TemplateMatch: '*' any run, a leading '^' and a trailing '$' anchor;
    otherwise the template may match anywhere in the string."""
    start = template.startswith('^')
    end = template.endswith('$')
    body = template[1 if start else 0:len(template) - 1 if end else len(template)]
    pattern = '.*'.join(re.escape(part) for part in body.split('*'))
    return re.compile(('^' if start else '') + pattern + ('$' if end else ''))


def read_suppressions(path):
    rules = collections.defaultdict(list)
    with open(path, encoding='utf-8') as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            kind, sep, template = line.partition(':')
            if not sep or not template:
                raise ValueError('%s:%d: expected type:template, got %r' % (path, number, line))
            rules[kind].append((template, template_regex(template)))
    return rules


def split_reports(text):
    """The reports of one file: from a WARNING line to its SUMMARY line."""
    reports, current = [], None
    for line in text.splitlines():
        if line.startswith('WARNING: ThreadSanitizer: '):
            current = [line]
        elif current is not None:
            current.append(line)
            if line.startswith('SUMMARY: ThreadSanitizer: '):
                reports.append(current)
                current = None
    if current is not None:
        reports.append(current)  # cut short (the process died while writing it)
    return reports


def matched_frames(report):
    """The frames TSan matches suppressions against: every stack of the report but the
    creation stacks of the mutexes it mentions (OutputReport in tsan_rtl_report.cpp)."""
    frames, in_mutex = [], False
    for line in report[1:]:
        if re.match(r'^  \S', line):
            in_mutex = line.lstrip().startswith('Mutex ') and 'created at' in line
            continue
        m = FRAME.match(line)
        if m and not in_mutex:
            frames.append({'function': m.group(2), 'file': m.group(3), 'module': m.group(4),
                           'offset': m.group(5)})
    return frames


class Symbolizer:
    """Function and file names of module+offset, inline frames included, cached."""

    def __init__(self):
        self.tool = shutil.which('llvm-symbolizer') or shutil.which('addr2line')
        self.cache = {}

    def symbolize(self, module, offsets):
        wanted = [o for o in offsets if (module, o) not in self.cache]
        if wanted and self.tool and os.path.exists(module):
            if os.path.basename(self.tool).startswith('llvm-symbolizer'):
                out = subprocess.run([self.tool, '--obj=' + module] + wanted, check=False,
                                     capture_output=True, text=True).stdout
                blocks = out.strip('\n').split('\n\n')
                for offset, block in zip(wanted, blocks):
                    lines = block.splitlines()
                    self.cache[(module, offset)] = [
                        (lines[i], lines[i + 1] if i + 1 < len(lines) else '')
                        for i in range(0, len(lines), 2)]
            else:
                for offset in wanted:
                    out = subprocess.run([self.tool, '-C', '-f', '-i', '-e', module, offset],
                                         check=False, capture_output=True, text=True).stdout
                    lines = out.splitlines()
                    self.cache[(module, offset)] = [
                        (lines[i], lines[i + 1] if i + 1 < len(lines) else '')
                        for i in range(0, len(lines), 2)]
        return {o: self.cache.get((module, o), []) for o in offsets}


def names(frames, symbolizer):
    """Every name a suppression may match: the frames' own, and for a frame TSan left
    unsymbolized, the offline symbolizer's (each inline frame too)."""
    out = []
    by_module = collections.defaultdict(list)
    for f in frames:
        out += [f['module']]
        if f['function'] == '<null>':
            by_module[f['module']].append(f['offset'])
        else:
            out += [f['function'], f['file']]
    for module, offsets in by_module.items():
        for offset, entries in symbolizer.symbolize(module, offsets).items():
            for fn, src in entries:
                if fn not in ('??', ''):
                    out += [fn, src.split(':')[0]]
    return out


def suppressed_by(report, rules, symbolizer):
    kind = report[0][len('WARNING: ThreadSanitizer: '):].split(' (pid=')[0]
    stype = KINDS.get(kind)
    if stype is None or not rules.get(stype):
        return None
    candidates = names(matched_frames(report), symbolizer)
    for template, regex in rules[stype]:
        if any(name and regex.search(name) for name in candidates):
            return '%s:%s' % (stype, template)
    return None


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    rules = read_suppressions(argv[0])
    symbolizer = Symbolizer()
    kept, dropped = 0, collections.Counter()
    for path in argv[1:]:
        with open(path, encoding='utf-8', errors='replace') as f:
            reports = split_reports(f.read())
        for report in reports:
            rule = suppressed_by(report, rules, symbolizer)
            if rule:
                dropped[rule] += 1
                continue
            kept += 1
            print('===== sanitizer report %s' % path)
            print('\n'.join(report))
    summary = ', '.join('%d by %s' % (n, rule) for rule, n in sorted(dropped.items()))
    sys.stderr.write('[tsan_filter] %d report(s) left, %d suppressed after offline '
                     'symbolization%s\n' % (kept, sum(dropped.values()),
                                            ' (' + summary + ')' if summary else ''))
    return 1 if kept else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
