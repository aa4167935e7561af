"""Seeded mutations of a file's bytes, for fuzzing the package's readers. A mutant is the file
with one to three edits: bytes overwritten, the end cut off, a line duplicated, removed, swapped
or re-indented, two keys swapped, or a value or a word replaced by a hostile value.

LMO_MUTANT_FACTOR=N runs N times the mutants of every test, LMO_MUTANT_SEED=S other ones."""
import os
import random
import re

# A `key: value` line of YAML (a block list item's first key too).
_KEY_LINE = re.compile(rb'^(\s*(?:-\s+)?)([A-Za-z_][\w]*)(\s*:\s*)(.*)$')
# A word: a number, name or key between white space and YAML's flow punctuation.
_TOKEN = re.compile(rb'[^\s\[\]{},:#]+')

# Values a reader must refuse or survive: non-finite, huge, tiny (YAML 1.1 reads 1e308 as a string,
# 1.0e+308 as a number), negative, beyond an integer type or a float, of the wrong type, YAML tags
# and aliases, deep nesting (MRPT's parser overflowed its stack at 30 000 levels), very long, not
# UTF-8, control characters.
HOSTILE_VALUES = (
    b'.nan', b'.inf', b'-.inf', b'nan', b'inf', b'-inf', b'1e308', b'1.0e+308', b'1.0e+309', b'-1.0e+308',
    b'1.0e-320', b'1e-320', b'-1', b'-0.0', b'0', b'4294967297', b'-9223372036854775809', b'9' * 400,
    b'9' * 5000, b'0x7fffffff', b'0o17', b'1_000', b'true', b'no', b'~', b'null', b'""', b'"text"', b"'1.5'",
    b'2001-12-14', b'2001-13-45', b'[]', b'{}', b'[1, 2]', b'{x: 1, y: 2}', b'[.nan, .inf]', b'[1e308, -1e308]',
    b'!!binary AAAA', b'!!float "nan"', b'!!python/object/apply:os.system ["true"]', b'*missing', b'&a [*a, *a]',
    b'[' * 60 + b']' * 60, b'[' * 3000 + b']' * 3000, b'{a: ' * 3000 + b'1' + b'}' * 3000,
    b'[' * 40000 + b']' * 40000, b'\n' + b'- ' * 40000 + b'1', b'x' * 100000, b'\xff\xfe\xc3\x28', b'\x00',
    b'\x13', b'\t', b'? complex', b'|\n  text',
)


def _lines(data):
    return data.split(b'\n')


def _key_lines(lines):
    return [i for i, line in enumerate(lines) if _KEY_LINE.match(line)]


def overwrite_bytes(rng, data):
    mutated = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        mutated[rng.randrange(len(mutated))] = rng.randrange(256)
    return bytes(mutated), 'bytes overwritten'


def truncate(rng, data):
    end = rng.randrange(len(data))
    return data[:end], 'cut at byte %d' % end


def duplicate_line(rng, data):
    lines = _lines(data)
    i = rng.randrange(len(lines))
    return b'\n'.join(lines[:i + 1] + lines[i:]), 'line %d twice' % (i + 1)


def remove_line(rng, data):
    lines = _lines(data)
    i = rng.randrange(len(lines))
    return b'\n'.join(lines[:i] + lines[i + 1:]), 'line %d removed' % (i + 1)


def swap_lines(rng, data):
    lines = _lines(data)
    i, k = rng.randrange(len(lines)), rng.randrange(len(lines))
    lines[i], lines[k] = lines[k], lines[i]
    return b'\n'.join(lines), 'lines %d and %d swapped' % (i + 1, k + 1)


def reindent_line(rng, data):
    lines = _lines(data)
    i = rng.randrange(len(lines))
    lines[i] = b' ' * rng.choice((1, 2, 4)) + lines[i] if rng.random() < 0.5 else lines[i].lstrip()
    return b'\n'.join(lines), 'line %d re-indented' % (i + 1)


def swap_keys(rng, data):
    lines = _lines(data)
    candidates = _key_lines(lines)
    if len(candidates) < 2:
        return overwrite_bytes(rng, data)
    i, k = rng.sample(candidates, 2)
    first, second = _KEY_LINE.match(lines[i]), _KEY_LINE.match(lines[k])
    lines[i] = first.group(1) + second.group(2) + first.group(3) + first.group(4)
    lines[k] = second.group(1) + first.group(2) + second.group(3) + second.group(4)
    return b'\n'.join(lines), 'keys of lines %d and %d swapped' % (i + 1, k + 1)


def hostile_value(rng, data):
    lines = _lines(data)
    candidates = _key_lines(lines)
    if not candidates:
        return overwrite_bytes(rng, data)
    i = rng.choice(candidates)
    match = _KEY_LINE.match(lines[i])
    value = rng.choice(HOSTILE_VALUES)
    lines[i] = match.group(1) + match.group(2) + match.group(3) + value
    return b'\n'.join(lines), 'line %d: %s = %r' % (i + 1, match.group(2).decode(), value[:40])


def hostile_word(rng, data):
    """A word anywhere (a value in a flow mapping, a field of a CARMEN record) replaced by a
    hostile value."""
    words = list(_TOKEN.finditer(data))
    if not words:
        return overwrite_bytes(rng, data)
    word = rng.choice(words)
    value = rng.choice(HOSTILE_VALUES)
    line = data.count(b'\n', 0, word.start()) + 1
    return data[:word.start()] + value + data[word.end():], 'line %d: %r = %r' % (line, word.group()[:40], value[:40])


YAML_MUTATIONS = (overwrite_bytes, truncate, duplicate_line, remove_line, swap_lines, reindent_line,
                  swap_keys, hostile_value, hostile_value, hostile_word, hostile_word)
LINE_RECORD_MUTATIONS = (overwrite_bytes, truncate, duplicate_line, remove_line, swap_lines,
                         hostile_word, hostile_word, hostile_word)


def run_size(count, seed):
    """(count, seed) of a test's mutants: its own constants, scaled and shifted for a longer run
    by LMO_MUTANT_FACTOR and LMO_MUTANT_SEED."""
    return count * int(os.environ.get('LMO_MUTANT_FACTOR', '1')), seed + int(os.environ.get('LMO_MUTANT_SEED', '0'))


def mutants(data, count, seed, mutations=YAML_MUTATIONS, max_edits=3):
    """count (description, bytes) mutants of data, the same for the same seed: each one to
    max_edits mutations drawn from `mutations`, applied in turn."""
    rng = random.Random(seed)
    for _ in range(count):
        mutated, edits = data, []
        for _ in range(rng.randint(1, max_edits)):
            if not mutated:
                break
            mutated, edit = rng.choice(mutations)(rng, mutated)
            edits.append(edit)
        yield '; '.join(edits), mutated
