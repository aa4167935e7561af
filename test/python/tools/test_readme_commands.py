"""Every command the README and docs/ show is written as the package takes it: each `rosrun
laser_moving_obstacles TOOL` names a tool whose --help lists every option the command uses, and
each `roslaunch laser_moving_obstacles FILE.launch` names a launch file that declares every
`arg:=` the command sets. (What the commands do is tested where each tool is.)"""
import pathlib
import re
import subprocess
import xml.etree.ElementTree as ElementTree

import pytest

from laser_moving_obstacles.datasets.rawlog import find_helper
from tool_runs import REPOSITORY, tool_command

PAGES = [REPOSITORY / 'README.md'] + sorted((REPOSITORY / 'docs').glob('*.md'))
COMMAND = re.compile(r'^ {4}(rosrun|roslaunch) laser_moving_obstacles (\S+)(.*)$')


def shown_commands():
    """(page, kind, target, arguments) of every command in an indented code block, continuation
    lines joined, comments dropped."""
    commands = []
    for page in PAGES:
        lines = page.read_text().splitlines()
        index = 0
        while index < len(lines):
            line = lines[index]
            while line.endswith('\\') and index + 1 < len(lines):
                index += 1
                line = line[:-1] + ' ' + lines[index].strip()
            match = COMMAND.match(line)
            if match:
                commands.append((page.name, match.group(1), match.group(2), match.group(3).split('#')[0]))
            index += 1
    return commands


COMMANDS = shown_commands()
_help_texts = {}


def help_text(tool):
    if tool not in _help_texts:
        command = [str(find_helper())] if tool == 'rawlog_dump' else tool_command(tool)
        completed = subprocess.run(command + ['--help'], capture_output=True, text=True, timeout=120)
        assert completed.returncode == 0, (tool, completed.stderr)
        _help_texts[tool] = completed.stdout
    return _help_texts[tool]


def test_the_pages_show_commands():
    assert len([c for c in COMMANDS if c[1] == 'rosrun']) > 20
    assert len([c for c in COMMANDS if c[1] == 'roslaunch']) > 8


@pytest.mark.parametrize('page,kind,tool,arguments', [c for c in COMMANDS if c[1] == 'rosrun'])
def test_rosrun_options_are_the_tools(page, kind, tool, arguments):
    options = set(re.findall(r'(?<![\w-])(--[a-z][a-z-]*)', arguments))
    known = set(re.findall(r'--[a-z][a-z-]*', help_text(tool)))
    assert options - known == set(), '%s: %s %s' % (page, tool, arguments)


@pytest.mark.parametrize('page,kind,launch,arguments', [c for c in COMMANDS if c[1] == 'roslaunch'])
def test_roslaunch_arguments_are_declared(page, kind, launch, arguments):
    path = REPOSITORY / 'launch' / launch
    assert path.is_file(), '%s: no launch/%s' % (page, launch)
    declared = {arg.get('name') for arg in ElementTree.parse(str(path)).getroot().iter('arg')}
    given = set(re.findall(r'(?<![\w/])([a-z_]+):=', arguments))
    assert given - declared == set(), '%s: %s %s' % (page, launch, arguments)
