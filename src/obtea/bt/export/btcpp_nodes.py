"""A C++ header registering the node types of the ports form in BehaviorTree.CPP v4.

``obtea export --format btcpp-nodes`` writes it next to the XML (``--format btcpp``). It
declares one class per node type the XML uses — a ``BT::ConditionNode`` per predicate, a
``BT::StatefulActionNode`` per action schema — whose ``providedPorts()`` are exactly the
ports of the XML's ``<TreeNodesModel>``, and ``obtea::registerNodes(factory, robot)`` that
registers them all. The classes call one interface the robot program implements,
``obtea::Robot``: ``holds(predicate, args)`` for conditions, ``start`` / ``running`` /
``halt(action, args)`` for actions (the execution contract of docs/EXPORTS.md), with the
port values in the predicate's or schema's argument order.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...strips import Task
from ..btcpp_xml import read_btcpp
from ..nodes import Node
from .btcpp import to_btcpp_xml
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
    classes, registrations = [], []
    for model in document.root.iter("TreeNodesModel"):
        for entry in model:
            if entry.tag not in ("Condition", "Action"):
                continue
            node_id, ports = entry.get("ID"), [port.get("name") for port in entry]
            cls = f"{node_id}_" if node_id in _RESERVED else node_id
            schema = schemas[node_id]
            classes.append(_CLASS.format(
                kind=entry.tag,
                signature=f"{schema}({', '.join(ports)})" if ports else schema,
                cls=cls,
                base="ConditionBase" if entry.tag == "Condition" else "ActionBase",
                schema=_cpp_string(schema),
                keys=", ".join(f'"{port}"' for port in ports),
                ports=", ".join(f'BT::InputPort<std::string>("{port}")' for port in ports),
            ))
            registrations.append(_REGISTER.format(cls=cls, id=node_id))
    return (
        _HEAD.format(name=task.name)
        + "".join(classes)
        + "\n}  // namespace nodes\n\n"
        + "/// Register every node type of the tree, bound to ``robot`` (which must outlive the trees).\n"
        + "inline void registerNodes(BT::BehaviorTreeFactory& factory, Robot& robot) {\n"
        + "".join(registrations)
        + "}\n\n}  // namespace obtea\n"
    )


def _cpp_string(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"', '\\"')
