#!/usr/bin/env python3
"""Checks BehaviorTree.CPP XML files against the rules BehaviorTree.CPP 4.10 applies when it
loads a file (docs/behaviour-trees.md, "What BehaviorTree.CPP 4.x accepts"), independently of
selfsim's writer: usage `check_btcpp_xml.py [--refuse] FILE...`. Each problem is printed as
FILE:LINE: rule: message; the exit status is 1 if any file breaks a rule (with --refuse: if any
file breaks none, for the files that must be refused)."""
import sys
import xml.parsers.expat

CONTROLS = {"Sequence", "Fallback", "ReactiveSequence", "ReactiveFallback", "Parallel",
            "ParallelAll", "SequenceWithMemory", "SequenceStar", "IfThenElse", "WhileDoElse",
            "AsyncSequence", "AsyncFallback", "TryCatch"}
DECORATORS = {"Inverter", "RetryUntilSuccessful", "KeepRunningUntilFailure", "Repeat", "Timeout",
              "Delay", "RunOnce", "ForceSuccess", "ForceFailure", "Precondition", "LoopInt",
              "LoopBool", "LoopDouble", "LoopString", "SkipUnlessUpdated"}
LEAVES = {"AlwaysSuccess", "AlwaysFailure", "Script", "ScriptCondition", "SetBlackboard", "Sleep",
          "UnsetBlackboard", "WasEntryUpdated", "WaitValueUpdate"}
BUILTIN_PORTS = {"Parallel": {"success_count", "failure_count"},
                 "RetryUntilSuccessful": {"num_attempts"}, "Repeat": {"num_cycles"},
                 "Timeout": {"msec"}, "Delay": {"delay_msec"}, "Script": {"code"},
                 "ScriptCondition": {"code"}, "Precondition": {"if", "else"},
                 "Sleep": {"msec"}, "RunOnce": {"then_skip"}}
GENERIC = {"Action", "Condition", "Control", "Decorator"}
RESERVED = {"name", "ID", "_autoremap", "_failureIf", "_successIf", "_skipIf", "_while",
            "_onHalted", "_onFailure", "_onSuccess", "_post"}
FORBIDDEN = set(" \t\n\r<>&\"'/\\:*?|.")


class Element:
    def __init__(self, name, attributes, line):
        self.name, self.attributes, self.line, self.children = name, attributes, line, []


def parse(path):
    parser = xml.parsers.expat.ParserCreate()
    stack, top = [], []

    def start(name, attributes):
        element = Element(name, attributes, parser.CurrentLineNumber)
        (stack[-1].children if stack else top).append(element)
        stack.append(element)

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda name: stack.pop()
    with open(path, "rb") as stream:
        parser.ParseFile(stream)
    return top[0]


def name_problem(name):
    if not name:
        return "it is empty"
    if name in ("Root", "root"):
        return "`Root` is reserved"
    for c in name:
        if ord(c) < 0x80 and (c in FORBIDDEN or ord(c) < 32 or ord(c) == 127):
            return "it holds %r" % c
    return None


def port_problem(name):
    if not name or not name[0].isascii() or not name[0].isalpha():
        return "it does not start with a letter"
    return name_problem(name) or ("it is reserved" if name in RESERVED else None)


def check(path):
    problems = []

    def fail(element, rule, message):
        problems.append("%s:%d: %s: %s" % (path, element.line, rule, message))

    root = parse(path)
    if root.name != "root":
        fail(root, "root", "the top element is <%s>, not <root>" % root.name)
        return problems
    if root.attributes.get("BTCPP_format") != "4":
        fail(root, "format", 'the <root> lacks BTCPP_format="4"')
    models = [e for e in root.children if e.name == "TreeNodesModel"]
    if len(models) > 1:
        fail(models[1], "model", "more than one <TreeNodesModel>")
    ports = {}  # node type declared in the model: its port names
    for model in models:
        for node in model.children:
            node_id = node.attributes.get("ID", "")
            if node.name not in GENERIC | {"SubTree"}:
                fail(node, "model", "<%s> is not a node category" % node.name)
            if name_problem(node_id):
                fail(node, "model", "model ID %r: %s" % (node_id, name_problem(node_id)))
            ports[node_id] = set()
            for port in node.children:
                port_name = port.attributes.get("name", "")
                if port.name not in ("input_port", "output_port", "inout_port"):
                    fail(port, "model", "<%s> is not a port" % port.name)
                elif port_problem(port_name):
                    fail(port, "port", "port %r: %s" % (port_name, port_problem(port_name)))
                elif "type" not in port.attributes:
                    fail(port, "port", "port %r has no type (Groot2 shows it)" % port_name)
                ports[node_id].add(port_name)
    known = CONTROLS | DECORATORS | LEAVES | set(ports)
    trees = {}
    for tree in root.children:
        if tree.name == "BehaviorTree":
            trees[tree.attributes.get("ID", "")] = tree
        elif tree.name not in ("TreeNodesModel", "include"):
            fail(tree, "root", "<%s> inside <root>" % tree.name)
    main = root.attributes.get("main_tree_to_execute")
    if main is None and len(trees) != 1:
        fail(root, "main", "several trees and no main_tree_to_execute")
    elif main is not None and main not in trees:
        fail(root, "main", "main_tree_to_execute names %r, which is not a tree here" % main)

    def node(element):
        kind = element.name
        count = len(element.children)
        if kind in GENERIC:
            fail(element, "compact", "<%s ID=...> is the generic form; BehaviorTree.CPP 4.7+ looks "
                 "the children of reactive nodes up by element name: write <%s .../>"
                 % (kind, element.attributes.get("ID", "?")))
        elif kind == "SubTree":
            if element.attributes.get("ID") not in trees:
                fail(element, "subtree", "no tree %r" % element.attributes.get("ID"))
            if count:
                fail(element, "children", "a <SubTree> has no children")
        elif kind not in known:
            fail(element, "registered", "node type <%s> is not registered (not built in, not in "
                 "the TreeNodesModel)" % kind)
        elif kind in CONTROLS and count == 0:
            fail(element, "children", "the control node <%s> has no children" % kind)
        elif kind in DECORATORS and count != 1:
            fail(element, "children", "the decorator <%s> has %d children, not 1" % (kind, count))
        elif kind not in CONTROLS | DECORATORS and count:
            fail(element, "children", "the leaf <%s> has children" % kind)
        model = element.attributes.get("ID", "") if kind in GENERIC else kind
        allowed = ports.get(model, BUILTIN_PORTS.get(model, set()))
        for attribute in element.attributes:
            if attribute in RESERVED or kind == "SubTree":
                continue
            if port_problem(attribute):
                fail(element, "port", "attribute %r: %s" % (attribute, port_problem(attribute)))
            elif attribute not in allowed:
                fail(element, "port", "<%s> has no port %r" % (model, attribute))
        if "ID" in element.attributes and kind not in GENERIC | {"SubTree"}:
            fail(element, "compact", "the attribute ID is not allowed on <%s>" % kind)
        for child in element.children:
            node(child)

    for tree_id, tree in trees.items():
        problem = name_problem(tree_id)
        if problem:
            fail(tree, "id", "the tree ID %r: %s" % (tree_id, problem))
        elif tree_id in known or tree_id == "SubTree":
            fail(tree, "id", "the tree ID %r is the name of a node type" % tree_id)
        if len(tree.children) != 1:
            fail(tree, "children", "the tree %r has %d root nodes, not 1"
                 % (tree_id, len(tree.children)))
        for child in tree.children:
            node(child)
    return problems


def main(arguments):
    refuse = arguments[:1] == ["--refuse"]
    files = arguments[1:] if refuse else arguments
    status = 0
    for path in files:
        try:
            problems = check(path)
        except xml.parsers.expat.ExpatError as error:
            problems = ["%s: malformed XML: %s" % (path, error)]
        if refuse and not problems:
            print("%s: breaks no rule, but must be refused" % path)
            status = 1
        if not refuse:
            for problem in problems:
                print(problem)
            status = 1 if problems else status
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
