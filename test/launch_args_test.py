#!/usr/bin/env python3
"""The launch files' arguments against their documentation.

roslaunch ignores an argument a launch file does not declare, so a misspelt `name:=value` in
README.md (e.g. `enable_on_start:=true` for `enabled_on_start`) silently does nothing. This test
reads every `name:=value` in README.md and checks that it is an argument of the launch file it
belongs to, and that every argument of every launch file has a doc= (`roslaunch --ros-args`).

Which launch file a `name:=value` belongs to: README.md is read in blocks (a paragraph, a list
item, one line of a fenced block); in a block, a `name:=value` belongs to the nearest launch file
named before it (`x.launch`, or `./scripts/demo.sh` = replay.launch, `./scripts/view_robot.sh` =
view_robot.launch), else to the first one named after it. A block with a `name:=value` and no
launch file is an error too: the reader could not know where the argument goes.

Run by catkin's run_tests (test/CMakeLists.txt), or alone: python3 test/launch_args_test.py
"""
import os
import re
import sys
import unittest
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAUNCH_DIR = os.path.join(ROOT, 'launch')
SCRIPTS = {'./scripts/demo.sh': 'replay.launch', './scripts/view_robot.sh': 'view_robot.launch'}

# A launch file or a script that forwards its arguments to one; `name:=` (not `_name:=`: rosrun's
# private parameters).
MENTION = re.compile(r'(\./scripts/[a-z_]+\.sh)|\b([a-z_]+\.launch)\b|(?<![\w/])([A-Za-z][A-Za-z0-9_]*):=')


def declared_args(path):
    """Arguments a launch file declares (not the values it passes to an <include>), with doc=."""
    root = ET.parse(path).getroot()
    args = {}

    def walk(element):
        for child in element:
            if child.tag == 'include':
                continue
            if child.tag == 'arg':
                args[child.get('name')] = child.get('doc')
            walk(child)

    walk(root)
    return args


def launch_files():
    return sorted(f for f in os.listdir(LAUNCH_DIR) if f.endswith('.launch'))


def readme_blocks(text):
    """(first line number, text) of each paragraph, list item and fenced line."""
    blocks, current, start, fenced = [], [], 0, False
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith('```'):
            fenced = not fenced
            if current:
                blocks.append((start, '\n'.join(current)))
            current = []
            continue
        if fenced:
            blocks.append((number, line))
            continue
        new_item = re.match(r'^(- |\* |\d+\. |#)', line) is not None
        if not line.strip() or new_item:
            if current:
                blocks.append((start, '\n'.join(current)))
            current = []
        if line.strip():
            if not current:
                start = number
            current.append(line)
    if current:
        blocks.append((start, '\n'.join(current)))
    return blocks


def readme_uses(text):
    """(line, name, launch file or None) for each `name:=value` in README text."""
    uses = []
    for start, block in readme_blocks(text):
        # rosrun's remappings and private parameters are not launch arguments.
        block = re.sub(r'`rosrun [^`]*`', '', block)
        items = []
        for m in MENTION.finditer(block):
            line = start + block.count('\n', 0, m.start())
            if m.group(1):
                items.append(('launch', SCRIPTS.get(m.group(1)), line))
            elif m.group(2):
                items.append(('launch', m.group(2), line))
            else:
                items.append(('arg', m.group(3), line))
        for i, (kind, name, line) in enumerate(items):
            if kind != 'arg':
                continue
            before = [n for k, n, _ in items[:i] if k == 'launch' and n]
            after = [n for k, n, _ in items[i + 1:] if k == 'launch' and n]
            launch = before[-1] if before else (after[0] if after else None)
            uses.append((line, name, launch))
    return uses


class LaunchArgsTest(unittest.TestCase):
    def setUp(self):
        self.args = {f: declared_args(os.path.join(LAUNCH_DIR, f)) for f in launch_files()}

    def test_every_argument_has_a_doc(self):
        self.assertGreater(len(self.args), 0)
        missing = ['%s: %s' % (f, name) for f, args in self.args.items()
                   for name, doc in args.items() if not (doc and doc.strip())]
        self.assertEqual(missing, [], 'arguments without doc=')

    def test_readme_arguments_exist(self):
        with open(os.path.join(ROOT, 'README.md')) as f:
            uses = readme_uses(f.read())
        self.assertGreater(len(uses), 0, 'README.md has no name:=value at all')
        wrong = []
        for line, name, launch in uses:
            if launch is None:
                wrong.append('README.md:%d: %s:= names no launch file' % (line, name))
            elif launch not in self.args:
                wrong.append('README.md:%d: %s:= for %s, which does not exist' % (line, name, launch))
            elif name not in self.args[launch]:
                wrong.append('README.md:%d: %s:= is not an argument of %s (it has: %s)' %
                             (line, name, launch, ' '.join(sorted(self.args[launch]))))
        self.assertEqual(wrong, [])

    def test_the_checker_catches_a_wrong_name(self):
        # The rule itself, on text with a known answer (the old README's typo).
        uses = readme_uses('- On the lab PC: `roslaunch sign_hand lab.launch mode:=hri`.\n'
                           '  Motors start disabled unless `enable_on_start:=true`.\n\n'
                           'Demo: `./scripts/demo.sh set:=letters`; `gestures:=true` on `lab.launch`.\n')
        self.assertEqual(uses, [(1, 'mode', 'lab.launch'), (2, 'enable_on_start', 'lab.launch'),
                                (4, 'set', 'replay.launch'), (4, 'gestures', 'replay.launch')])
        self.assertNotIn('enable_on_start', self.args['lab.launch'])
        self.assertIn('enabled_on_start', self.args['lab.launch'])


if __name__ == '__main__':
    if any(a.startswith('--gtest_output') for a in sys.argv):
        import rosunit  # writes the JUnit XML catkin_test_results reads
        rosunit.unitrun('sign_hand', 'launch_args', LaunchArgsTest)
    else:
        unittest.main()
