// obtea-btcpp-driver: ticks a BehaviorTree.CPP XML over a simulated robot, in BehaviorTree.CPP
// itself (the library it is linked against; scripts/build-btcpp.sh builds it with 4.10.0).
//
//   obtea-btcpp-driver --world WORLD.json --tree TREE.xml [--max-ticks N] [--btlog OUT.btlog]
//                      [--one-action-per-tick]
//
// The world file (written by obtea.bt.btcpp_driver.world_json, or by hand):
//
//   {
//     "nodes": [{"id": "PutDown", "kind": "Action", "ports": ["item", "place"]},
//               {"id": "On", "kind": "Condition", "ports": ["obj", "place"]}, ...],
//     "conditions": {"On(Coffee,Table1)": "On(Coffee,Table1)", ...},
//     "actions": {"PutDown(Coffee,Table1)": {"name": "PutDown(Coffee,Table1)",
//                 "pre": ["Holding(Coffee)", "~HandEmpty"], "add": [...], "del": [...],
//                 "cost": 1, "ticks": 2}, ...},
//     "state": ["HandEmpty", ...],                       // the atoms true at the start
//     "goal": [["On(Coffee,Table1)"], ["~Holding(Coffee)", "A"]],   // DNF terms, optional
//     "failures": [{"action": "MoveTo(Table1)", "attempt": 1, "at_tick": 2,
//                   "permanent": false}],               // optional
//     "random_failures": {"probability": 0.1, "seed": 7},  // optional
//     "perturbations": [{"tick": 5, "add": [...], "del": [...]}]     // optional
//   }
//
// Every node type of "nodes" is registered with its string input ports. A leaf's key is its
// node type followed by its port values in the declared order, `ID(v1,v2)` (just `ID` without
// ports); "conditions" maps a condition's key to its atom, "actions" an action's key to the
// ground action. A condition succeeds when its atom is in the state. An action fails at once
// when its key is unknown, it is broken or a precondition is false ("refused"); otherwise it
// starts and runs for "ticks" ticks (the start is the first), then applies its effects and
// succeeds. A started action whose add effects all hold and whose delete effects all do not
// is "spurious" (it changes nothing). Failures: the `attempt`-th start of `action` (counting
// from 1) fails at its `at_tick`-th tick (default 1) without effects, and every later start
// fails at once when `permanent`; with "random_failures" every started attempt fails with the
// given probability at a random tick of its run (std::mt19937 seeded with "seed"). A
// perturbation changes the state just before the tick numbered `tick` (the first is 1).
//
// The tree is ticked with tickExactlyOnce() and never halted, until its root returns SUCCESS
// or FAILURE or --max-ticks (default 500) ticks have run. --one-action-per-tick drives the
// plain form (`obtea export --plain`, obtea's reference semantics) instead: a started action
// takes its effects at once and reports RUNNING, and the driver halts the tree after every
// RUNNING tick (those halts are not counted in "halted"). Result, one JSON object on stdout:
//
//   {"status": "SUCCESS" | "FAILURE" | "RUNNING" | "LOAD_ERROR" | "TICK_ERROR", "error": "...",
//    "ticks": n, "statuses": [root status of each tick], "goal_at_start": [bool per tick],
//    "started": [...], "completed": [...], "failed": [...], "halted": [...],
//    "refused": [...], "spurious": [...], "cost": c, "condition_ticks": n,
//    "state": [sorted atoms], "goal_reached": bool, "failure_reason": "..."}
//
// "failure_reason" is the root blackboard's string entry `obtea_failure` (what the goal
// guard's _onFailure script of `obtea export --retries N` writes), present only when set.
//
// Action lists hold ground names in order. "halted" are the halts the tree itself made while
// running (a run cut short by --max-ticks halts its action afterwards; that is not counted).
// --btlog writes BehaviorTree.CPP's own FileLogger2 log of the run. Exit status: 0 when a
// result was printed (whatever the run did), 2 for bad arguments or an unreadable world file.

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <behaviortree_cpp/bt_factory.h>
#include <behaviortree_cpp/contrib/json.hpp>
#include <behaviortree_cpp/loggers/bt_file_logger_v2.h>


constexpr const char* kFailureKey = "obtea_failure";
using json = nlohmann::json;

namespace {

struct GroundAction {
  std::string name;
  std::vector<std::string> pre;  // literals: "Atom" or "~Atom"
  std::vector<std::string> add;
  std::vector<std::string> del;
  double cost = 0;
  int ticks = 1;
};

struct PlannedFailure {
  std::string action;
  int attempt = 1;
  int at_tick = 1;
  bool permanent = false;
};

struct Perturbation {
  int tick = 0;
  std::vector<std::string> add;
  std::vector<std::string> del;
};

/// The simulated robot: the state, the ground actions, the failure plan and what happened.
class World {
 public:
  std::set<std::string> state;
  std::map<std::string, std::string> conditions;
  std::map<std::string, GroundAction> actions;
  std::vector<std::vector<std::string>> goal;
  std::vector<PlannedFailure> failures;
  std::vector<Perturbation> perturbations;
  double failure_probability = 0;
  std::mt19937 rng{0};
  bool one_action_per_tick = false;
  bool driver_halts = false;  // the driver is halting the tree (--one-action-per-tick)
  std::set<std::string> broken;
  std::map<std::string, int> attempts;
  bool recording = true;

  std::vector<std::string> started, completed, failed, halted, refused, spurious;
  double cost = 0;
  long condition_ticks = 0;

  bool holds(const std::string& literal) const {
    if (!literal.empty() && literal[0] == '~') {
      return state.count(literal.substr(1)) == 0;
    }
    return state.count(literal) > 0;
  }

  bool goal_holds() const {
    for (const auto& term : goal) {
      if (std::all_of(term.begin(), term.end(), [this](const std::string& lit) { return holds(lit); })) {
        return true;
      }
    }
    return false;
  }

  void record(std::vector<std::string>& list, const std::string& name) {
    if (recording) {
      list.push_back(name);
    }
  }

  /// The action's effects and cost: it has finished.
  void complete(const GroundAction& action) {
    for (const auto& atom : action.del) {
      state.erase(atom);
    }
    for (const auto& atom : action.add) {
      state.insert(atom);
    }
    cost += action.cost;
    record(completed, action.name);
  }
};

/// One execution of an action node: how many ticks it has run and when it is to fail.
struct Attempt {
  const GroundAction* action = nullptr;
  int elapsed = 0;
  int fail_at = 0;  // 0: does not fail
  bool permanent = false;
};

std::string key_of(BT::TreeNode& node, const std::string& id, const std::vector<std::string>& ports) {
  if (ports.empty()) {
    return id;
  }
  std::string key = id + "(";
  for (size_t i = 0; i < ports.size(); ++i) {
    auto value = node.getInput<std::string>(ports[i]);
    if (!value) {
      throw BT::RuntimeError("node ", node.name(), ": missing input port ", ports[i], ": ", value.error());
    }
    key += (i ? "," : "") + value.value();
  }
  return key + ")";
}

class SimCondition final : public BT::ConditionNode {
 public:
  SimCondition(const std::string& name, const BT::NodeConfig& config, World& world, std::string id,
               std::vector<std::string> ports)
      : BT::ConditionNode(name, config), world_(world), id_(std::move(id)), ports_(std::move(ports)) {}

  BT::NodeStatus tick() override {
    world_.condition_ticks++;
    auto found = world_.conditions.find(key_of(*this, id_, ports_));
    return found != world_.conditions.end() && world_.state.count(found->second) ? BT::NodeStatus::SUCCESS
                                                                                 : BT::NodeStatus::FAILURE;
  }

 private:
  World& world_;
  std::string id_;
  std::vector<std::string> ports_;
};

class SimAction final : public BT::StatefulActionNode {
 public:
  SimAction(const std::string& name, const BT::NodeConfig& config, World& world, std::string id,
            std::vector<std::string> ports)
      : BT::StatefulActionNode(name, config), world_(world), id_(std::move(id)), ports_(std::move(ports)) {}

  BT::NodeStatus onStart() override {
    const std::string key = key_of(*this, id_, ports_);
    auto found = world_.actions.find(key);
    if (found == world_.actions.end()) {
      world_.record(world_.refused, key);
      return BT::NodeStatus::FAILURE;
    }
    const GroundAction& action = found->second;
    bool applicable = world_.broken.count(action.name) == 0;
    for (const auto& literal : action.pre) {
      applicable = applicable && world_.holds(literal);
    }
    if (!applicable) {
      world_.record(world_.refused, action.name);
      return BT::NodeStatus::FAILURE;
    }
    bool changes = false;
    for (const auto& atom : action.add) {
      changes = changes || world_.state.count(atom) == 0;
    }
    for (const auto& atom : action.del) {
      changes = changes || world_.state.count(atom) > 0;
    }
    if (!changes) {
      world_.record(world_.spurious, action.name);
    }
    world_.record(world_.started, action.name);
    attempt_ = Attempt{&action, 0, 0, false};
    const int number = ++world_.attempts[action.name];
    const int duration = std::max(1, action.ticks);
    for (const auto& failure : world_.failures) {
      if (failure.action == action.name && failure.attempt == number) {
        attempt_.fail_at = std::max(1, failure.at_tick);
        attempt_.permanent = failure.permanent;
      }
    }
    if (attempt_.fail_at == 0 && world_.failure_probability > 0) {
      std::uniform_real_distribution<double> chance(0.0, 1.0);
      if (chance(world_.rng) < world_.failure_probability) {
        std::uniform_int_distribution<int> tick(1, duration);
        attempt_.fail_at = tick(world_.rng);
      }
    }
    if (world_.one_action_per_tick) {  // done (or failed) within the tick, which it ends
      if (attempt_.fail_at != 0) {
        return fail();
      }
      world_.complete(action);
      return BT::NodeStatus::RUNNING;
    }
    return onRunning();
  }

  BT::NodeStatus onRunning() override {
    const GroundAction& action = *attempt_.action;
    attempt_.elapsed++;
    if (attempt_.fail_at == attempt_.elapsed) {
      return fail();
    }
    if (attempt_.elapsed < std::max(1, action.ticks)) {
      return BT::NodeStatus::RUNNING;
    }
    world_.complete(action);
    return BT::NodeStatus::SUCCESS;
  }

  void onHalted() override {
    if (!world_.driver_halts) {
      world_.record(world_.halted, attempt_.action ? attempt_.action->name : id_);
    }
  }

 private:
  BT::NodeStatus fail() {
    if (attempt_.permanent) {
      world_.broken.insert(attempt_.action->name);
    }
    world_.record(world_.failed, attempt_.action->name);
    return BT::NodeStatus::FAILURE;
  }

  World& world_;
  std::string id_;
  std::vector<std::string> ports_;
  Attempt attempt_;
};

std::vector<std::string> strings(const json& value) {
  return value.is_null() ? std::vector<std::string>{} : value.get<std::vector<std::string>>();
}

void load_world(const json& data, World& world) {
  for (const auto& atom : strings(data.value("state", json::array()))) {
    world.state.insert(atom);
  }
  // items() refers into its object, so the objects must outlive the loops
  const json conditions = data.value("conditions", json::object());
  const json actions = data.value("actions", json::object());
  for (const auto& [key, atom] : conditions.items()) {
    world.conditions[key] = atom.get<std::string>();
  }
  for (const auto& [key, spec] : actions.items()) {
    GroundAction action;
    action.name = spec.value("name", key);
    action.pre = strings(spec.value("pre", json::array()));
    action.add = strings(spec.value("add", json::array()));
    action.del = strings(spec.value("del", json::array()));
    action.cost = spec.value("cost", 0.0);
    action.ticks = spec.value("ticks", 1);
    world.actions[key] = action;
  }
  for (const auto& term : data.value("goal", json::array())) {
    world.goal.push_back(strings(term));
  }
  for (const auto& spec : data.value("failures", json::array())) {
    world.failures.push_back({spec.at("action").get<std::string>(), spec.value("attempt", 1),
                              spec.value("at_tick", 1), spec.value("permanent", false)});
  }
  if (data.contains("random_failures")) {
    const auto& spec = data["random_failures"];
    world.failure_probability = spec.value("probability", 0.0);
    world.rng.seed(spec.value("seed", 0u));
  }
  for (const auto& spec : data.value("perturbations", json::array())) {
    world.perturbations.push_back({spec.at("tick").get<int>(), strings(spec.value("add", json::array())),
                                   strings(spec.value("del", json::array()))});
  }
}

void register_nodes(const json& data, BT::BehaviorTreeFactory& factory, World& world) {
  for (const auto& spec : data.value("nodes", json::array())) {
    const std::string id = spec.at("id").get<std::string>();
    const std::string kind = spec.value("kind", "Action");
    const std::vector<std::string> ports = strings(spec.value("ports", json::array()));
    BT::PortsList list;
    for (const auto& port : ports) {
      list.insert(BT::InputPort<std::string>(port));
    }
    if (kind == "Condition") {
      BT::TreeNodeManifest manifest{BT::NodeType::CONDITION, id, list, {}};
      factory.registerBuilder(manifest, [&world, id, ports](const std::string& name, const BT::NodeConfig& config) {
        return std::make_unique<SimCondition>(name, config, world, id, ports);
      });
    } else {
      BT::TreeNodeManifest manifest{BT::NodeType::ACTION, id, list, {}};
      factory.registerBuilder(manifest, [&world, id, ports](const std::string& name, const BT::NodeConfig& config) {
        return std::make_unique<SimAction>(name, config, world, id, ports);
      });
    }
  }
}

const char* status_name(BT::NodeStatus status) {
  switch (status) {
    case BT::NodeStatus::SUCCESS: return "SUCCESS";
    case BT::NodeStatus::FAILURE: return "FAILURE";
    case BT::NodeStatus::RUNNING: return "RUNNING";
    default: return "IDLE";
  }
}

int usage(const std::string& message) {
  std::cerr << "obtea-btcpp-driver: " << message << "\n"
            << "usage: obtea-btcpp-driver --world WORLD.json --tree TREE.xml [--max-ticks N] [--btlog OUT.btlog]"
               " [--one-action-per-tick]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_path, tree_path, btlog_path;
  long max_ticks = 500;
  bool one_action_per_tick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--one-action-per-tick") {
      one_action_per_tick = true;
      continue;
    }
    if (i + 1 >= argc) {
      return usage("missing value after " + arg);
    }
    const std::string value = argv[++i];
    if (arg == "--world") {
      world_path = value;
    } else if (arg == "--tree") {
      tree_path = value;
    } else if (arg == "--btlog") {
      btlog_path = value;
    } else if (arg == "--max-ticks") {
      try {
        max_ticks = std::stol(value);
      } catch (const std::exception&) {
        return usage("--max-ticks needs a number, not " + value);
      }
    } else {
      return usage("unknown option " + arg);
    }
  }
  if (world_path.empty() || tree_path.empty()) {
    return usage("--world and --tree are required");
  }
  json data;
  World world;
  try {
    std::ifstream in(world_path);
    if (!in) {
      return usage("cannot read the world file " + world_path);
    }
    data = json::parse(in);
    load_world(data, world);
  } catch (const std::exception& err) {
    return usage("bad world file " + world_path + ": " + err.what());
  }
  world.one_action_per_tick = one_action_per_tick;

  json result;
  result["status"] = "LOAD_ERROR";
  std::vector<std::string> statuses;
  std::vector<bool> goal_at_start;
  {
    BT::BehaviorTreeFactory factory;
    register_nodes(data, factory, world);
    std::optional<BT::Tree> tree;
    try {
      tree.emplace(factory.createTreeFromFile(tree_path));
    } catch (const std::exception& err) {
      result["error"] = err.what();
    }
    if (tree) {
      std::unique_ptr<BT::FileLogger2> logger;
      if (!btlog_path.empty()) {
        logger = std::make_unique<BT::FileLogger2>(*tree, btlog_path);
      }
      BT::NodeStatus status = BT::NodeStatus::RUNNING;
      try {
        for (long tick = 1; tick <= max_ticks && status == BT::NodeStatus::RUNNING; ++tick) {
          for (const auto& change : world.perturbations) {
            if (change.tick == tick) {
              for (const auto& atom : change.del) world.state.erase(atom);
              for (const auto& atom : change.add) world.state.insert(atom);
            }
          }
          goal_at_start.push_back(world.goal_holds());
          status = tree->tickExactlyOnce();
          statuses.push_back(status_name(status));
          if (one_action_per_tick && status == BT::NodeStatus::RUNNING) {
            world.driver_halts = true;
            tree->haltTree();
            world.driver_halts = false;
          }
        }
        result["status"] = status_name(status);
      } catch (const std::exception& err) {
        result["status"] = "TICK_ERROR";
        result["error"] = err.what();
      }
      world.recording = false;
      // The reason a tree written with the failure policy leaves when its root fails.
      std::string failure_reason;
      if (tree->rootBlackboard()->get(kFailureKey, failure_reason)) {
        result["failure_reason"] = failure_reason;
      }
      if (logger) {
        // FileLogger2's writer thread drains its queue every 10 ms, and a logger destroyed
        // sooner after the last transition loses them (seen with 4.10.0): give it time.
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        logger->flush();
        logger.reset();  // the run is logged; the teardown's halts are not
      }
      tree->haltTree();
    }
  }
  std::vector<std::string> state(world.state.begin(), world.state.end());
  result["ticks"] = statuses.size();
  result["statuses"] = statuses;
  result["goal_at_start"] = goal_at_start;
  result["started"] = world.started;
  result["completed"] = world.completed;
  result["failed"] = world.failed;
  result["halted"] = world.halted;
  result["refused"] = world.refused;
  result["spurious"] = world.spurious;
  result["cost"] = world.cost;
  result["condition_ticks"] = world.condition_ticks;
  result["state"] = state;
  result["goal_reached"] = world.goal_holds();
  std::cout << result.dump() << std::endl;
  return 0;
}
