"""A C++ header registering the node types of the ports form in BehaviorTree.CPP v4.

``obtea export --format btcpp-nodes`` writes it next to the XML (``--format btcpp``). It
declares one class per node type the XML uses — a ``BT::ConditionNode`` per predicate, a
``BT::StatefulActionNode`` per action schema — whose ``providedPorts()`` are exactly the
ports of the XML's ``<TreeNodesModel>``, and ``obtea::registerNodes(factory, robot)`` that
registers them all. The classes call one interface the robot program implements,
``obtea::Robot``: ``holds(predicate, args)`` for conditions, ``start`` / ``running`` /
``halt(action, args)`` for actions (the execution contract of docs/EXPORTS.md), with the
port values in the predicate's or schema's argument order.

Two headers, one per need:

* the **domain** header (:func:`to_btcpp_domain_header`, ``obtea export --format btcpp-nodes
  --domain D``, no goal needed): every predicate and action-schema family of the domain, so
  one compiled robot program runs every tree later planned in that domain; each port's
  description names the domain type(s) its values have (``item``, ``place|item``) or the
  constants a label puts there;
* the **tree** header (:func:`to_btcpp_nodes_header`): only the node types one tree uses, for
  a ground problem file that has no domain.

The IDs and ports of both are those of the ports-form XML, which names node types in the
domain's order (:class:`~obtea.bt.export.btcpp.NodeTypes`), so a domain header matches every
tree of the domain.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...strips import Task
from ..btcpp_xml import read_btcpp
from ..nodes import Node
from .btcpp import NodeTypes, label_arguments, to_btcpp_xml
from .names import split_ground_name

if TYPE_CHECKING:
    from ...domain.model import Domain

#: C++ keywords (and names the header itself uses), which a class may not be called.
_RESERVED = frozenset("""
alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t
char32_t class compl concept const consteval constexpr constinit const_cast continue co_await
co_return co_yield decltype default delete do double dynamic_cast else enum explicit export
extern false float for friend goto if inline int long mutable namespace new noexcept not
not_eq nullptr operator or or_eq private protected public register reinterpret_cast requires
return short signed sizeof static static_assert static_cast struct switch template this
thread_local throw true try typedef typeid typename union unsigned using virtual void volatile
wchar_t while xor xor_eq Robot ConditionBase ActionBase registerNodes BT std
""".split())

_HEAD = """\
// BehaviorTree.CPP v4 node types for {name}, written by `obtea export --format btcpp-nodes`.
// {scope}
//
// Implement obtea::Robot once, then
//     BT::BehaviorTreeFactory factory;
//     obtea::registerNodes(factory, robot);
//     auto tree = factory.createTreeFromFile("tree.xml");   // obtea export --format btcpp
//     tree.tickWhileRunning();    // SUCCESS only when the goal holds; never halt it
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <behaviortree_cpp/bt_factory.h>

namespace obtea {{

/// What the robot does; every node type below calls it.
class Robot {{
 public:
  virtual ~Robot() = default;
  /// Whether predicate(args) holds now: a condition node's SUCCESS or FAILURE. Never RUNNING.
  virtual bool holds(const std::string& predicate, const std::vector<std::string>& args) = 0;
  /// Start action(args): RUNNING while it executes, SUCCESS when done, FAILURE if it cannot start.
  virtual BT::NodeStatus start(const std::string& action, const std::vector<std::string>& args) = 0;
  /// Each later tick while it runs: RUNNING, SUCCESS when done (its effects hold), FAILURE.
  virtual BT::NodeStatus running(const std::string& action, const std::vector<std::string>& args) = 0;
  /// The tree pre-empted the action (a re-checked condition stopped holding): stop it.
  virtual void halt(const std::string& action, const std::vector<std::string>& args) = 0;
}};

namespace detail {{
/// The values of a node's string input ports, in order; a missing one is an error.
inline std::vector<std::string> inputs(BT::TreeNode& node, const std::vector<std::string>& keys) {{
  std::vector<std::string> values;
  for (const std::string& key : keys) {{
    auto value = node.getInput<std::string>(key);
    if (!value) {{
      throw BT::RuntimeError("node ", node.name(), ": missing input port ", key, ": ", value.error());
    }}
    values.push_back(value.value());
  }}
  return values;
}}
}}  // namespace detail

/// A condition node: SUCCESS when robot.holds(predicate, ports) is true, else FAILURE.
class ConditionBase : public BT::ConditionNode {{
 public:
  ConditionBase(const std::string& name, const BT::NodeConfig& config, Robot& robot,
                std::string predicate, std::vector<std::string> ports)
      : BT::ConditionNode(name, config), robot_(robot), predicate_(std::move(predicate)), ports_(std::move(ports)) {{}}
  BT::NodeStatus tick() override {{
    return robot_.holds(predicate_, detail::inputs(*this, ports_)) ? BT::NodeStatus::SUCCESS
                                                                   : BT::NodeStatus::FAILURE;
  }}

 private:
  Robot& robot_;
  std::string predicate_;
  std::vector<std::string> ports_;
}};

/// An action node: robot.start, then robot.running on every tick until not RUNNING; robot.halt.
class ActionBase : public BT::StatefulActionNode {{
 public:
  ActionBase(const std::string& name, const BT::NodeConfig& config, Robot& robot,
             std::string action, std::vector<std::string> ports)
      : BT::StatefulActionNode(name, config), robot_(robot), action_(std::move(action)), ports_(std::move(ports)) {{}}
  BT::NodeStatus onStart() override {{
    args_ = detail::inputs(*this, ports_);
    return robot_.start(action_, args_);
  }}
  BT::NodeStatus onRunning() override {{ return robot_.running(action_, args_); }}
  void onHalted() override {{ robot_.halt(action_, args_); }}

 private:
  Robot& robot_;
  std::string action_;
  std::vector<std::string> ports_;
  std::vector<std::string> args_;
}};

namespace nodes {{
"""

_CLASS = """
/// {kind} {signature}
class {cls} final : public {base} {{
 public:
  {cls}(const std::string& name, const BT::NodeConfig& config, Robot& robot)
      : {base}(name, config, robot, "{schema}", {{{keys}}}) {{}}
  static BT::PortsList providedPorts() {{ return {{{ports}}}; }}
}};
"""

_REGISTER = """\
  factory.registerBuilder<nodes::{cls}>("{id}", [&robot](const std::string& name, const BT::NodeConfig& config) {{
    return std::make_unique<nodes::{cls}>(name, config, robot);
  }});
"""


def to_btcpp_nodes_header(tree: Node, task: Task, domain: Domain | None = None) -> str:
    """The C++ header of the node types ``to_btcpp_xml(tree, task, domain)`` declares.

    It is made from that XML's ``<TreeNodesModel>``, so its IDs and ports are the XML's.
    """
    document = read_btcpp(to_btcpp_xml(tree, task, domain))
    schemas: dict[str, str] = {}
    for leaf in document.leaves:
        schemas.setdefault(leaf.id, split_ground_name(leaf.name or leaf.id).schema)
    entries = []
    for model in document.root.iter("TreeNodesModel"):
        for entry in model:
            if entry.tag in ("Condition", "Action"):
                node_id = entry.get("ID") or ""
                ports = [(port.get("name") or "", "") for port in entry]
                entries.append((entry.tag, node_id, schemas[node_id], ports))
    return _header(task.name, "The node types of one tree; the domain header "
                   "(--domain D without a goal) registers those of every tree.", entries)


def to_btcpp_domain_header(domain: Domain) -> str:
    """The C++ header registering every predicate and action-schema family of ``domain``.

    Its node types are those every ports-form XML of the domain uses (same IDs, same ports),
    whatever the goal; each port's description is the domain type of its values.
    """
    types = NodeTypes(domain, flat=False)
    entries = []
    for schema, node_type in types.declared():
        described = _port_types(domain, node_type.kind, schema, len(node_type.ports))
        entries.append((node_type.kind, node_type.id, schema, list(zip(node_type.ports, described))))
    return _header(domain.name, "Every node type of the domain: one compiled program runs every tree "
                   "planned in it.", entries)


def _port_types(domain: Domain, kind: str, schema: str, arity: int) -> list[str]:
    """What each argument position holds: its parameters' types (``item``, ``item|place``),
    or the constants labels write there (``On|Off``)."""
    if kind == "Condition":
        return [parameter.type for parameter in domain.predicates[schema].parameters]
    seen: list[list[str]] = [[] for _ in range(arity)]
    for action in domain.actions:
        args = label_arguments(action)
        if action.family != schema or len(args) != arity:
            continue
        types = {parameter.name: parameter.type for parameter in action.parameters}
        for position, arg in enumerate(args):
            for name in types.get(arg, arg).split("|"):
                if name not in seen[position]:
                    seen[position].append(name)
    return ["|".join(names) for names in seen]


def _header(name: str, scope: str, entries: list[tuple[str, str, str, list[tuple[str, str]]]]) -> str:
    """The header text of node types ``(kind, ID, schema, [(port, description), ...])``."""
    classes, registrations = [], []
    for kind, node_id, schema, ports in entries:
        cls = f"{node_id}_" if node_id in _RESERVED else node_id
        names = [port for port, _description in ports]
        classes.append(_CLASS.format(
            kind=kind,
            signature=f"{schema}({', '.join(_typed(port, description) for port, description in ports)})" if ports else schema,
            cls=cls,
            base="ConditionBase" if kind == "Condition" else "ActionBase",
            schema=_cpp_string(schema),
            keys=", ".join(f'"{port}"' for port in names),
            ports=", ".join(_input_port(port, description) for port, description in ports),
        ))
        registrations.append(_REGISTER.format(cls=cls, id=node_id))
    return (
        _HEAD.format(name=name, scope=scope)
        + "".join(classes)
        + "\n}  // namespace nodes\n\n"
        + "/// Register every node type above, bound to ``robot`` (which must outlive the trees).\n"
        + "inline void registerNodes(BT::BehaviorTreeFactory& factory, Robot& robot) {\n"
        + "".join(registrations)
        + "}\n\n}  // namespace obtea\n"
    )


def _typed(port: str, description: str) -> str:
    return f"{port}: {description}" if description else port


def _input_port(port: str, description: str) -> str:
    if not description:
        return f'BT::InputPort<std::string>("{port}")'
    return f'BT::InputPort<std::string>("{port}", "{_cpp_string(description)}")'


def _cpp_string(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"', '\\"')
