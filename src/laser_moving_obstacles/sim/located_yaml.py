"""YAML loading that remembers the line of every mapping key and list item, so a validation
error can name the line of the bad value. Whatever the text, it returns or raises yaml.YAMLError."""
from collections.abc import Hashable

import yaml

MAX_DEPTH = 100  # nesting levels: far more than a world file has, far less than Python's recursion limit


class LocatedDict(dict):
    """A mapping from a YAML file; `line` is its own line, `key_lines[key]` the line of a key."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.line = 0
        self.key_lines = {}


class LocatedList(list):
    """A sequence from a YAML file; `line` is its own line, `item_lines[i]` the line of item i."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.line = 0
        self.item_lines = []


class _LocatingLoader(yaml.SafeLoader):
    depth = 0

    def compose_node(self, parent, index):
        # PyYAML composes and constructs recursively: deeper text would raise RecursionError.
        if self.depth >= MAX_DEPTH:
            raise yaml.composer.ComposerError(None, None, 'nested more than %d levels deep' % MAX_DEPTH,
                                              self.peek_event().start_mark)
        self.depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1

    def construct_object(self, node, deep=False):
        # A scalar that PyYAML's constructors cannot convert (an integer of more than 4300
        # digits, a date of month 13) raises ValueError.
        try:
            return super().construct_object(node, deep)
        except ValueError as error:
            raise yaml.constructor.ConstructorError(None, None, 'cannot read %r: %s' % (
                node.value[:40] if isinstance(node.value, str) else node.tag, str(error).split(':')[0]),
                node.start_mark)


def _construct_mapping(loader, node):
    loader.flatten_mapping(node)
    mapping = LocatedDict()
    mapping.line = node.start_mark.line + 1
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, Hashable):
            raise yaml.constructor.ConstructorError(None, None, 'a key must be a single value, not a list or mapping',
                                                    key_node.start_mark)
        mapping[key] = loader.construct_object(value_node, deep=True)
        mapping.key_lines[key] = key_node.start_mark.line + 1
    return mapping


def _construct_sequence(loader, node):
    sequence = LocatedList(loader.construct_object(child, deep=True) for child in node.value)
    sequence.line = node.start_mark.line + 1
    sequence.item_lines = [child.start_mark.line + 1 for child in node.value]
    return sequence


_LocatingLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_LocatingLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def load_located_yaml(text):
    """Parses YAML text into LocatedDict / LocatedList containers (raises yaml.YAMLError)."""
    return yaml.load(text, Loader=_LocatingLoader)
