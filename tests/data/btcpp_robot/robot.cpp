// A robot program as a robot team writes it against the domain header of
// `obtea export --format btcpp-nodes --domain D`: it registers the domain's node types once,
// then loads and runs any number of trees planned later in that domain.
//
//   robot WORLD.json TREE1.xml [TREE2.xml ...]
//
// WORLD.json: {"state": [atoms], "actions": {"PutDown(Coffee,Table1)": {"pre": [literals],
// "add": [atoms], "del": [atoms]}, ...}}. Ground names are the header's schema name with the
// port values, `PutDown(Coffee,Table1)`. Every action takes two ticks. Each tree starts from
// the world's state and is ticked with tickExactlyOnce() until it stops; one JSON line per
// tree: {"tree": path, "status": ..., "ticks": n, "done": [actions], "halted": n}.
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <behaviortree_cpp/contrib/json.hpp>

#include "nodes.hpp"

namespace {

using json = nlohmann::json;

std::string ground(const std::string& name, const std::vector<std::string>& args) {
  if (args.empty()) {
    return name;
  }
  std::string text = name + "(";
  for (size_t i = 0; i < args.size(); ++i) {
    text += (i ? "," : "") + args[i];
  }
  return text + ")";
}

class SimulatedRobot : public obtea::Robot {
 public:
  explicit SimulatedRobot(const json& world) : world_(world) {}

  void reset() {
    state_ = world_.at("state").get<std::set<std::string>>();
    done_.clear();
    halted_ = 0;
  }

  bool holds(const std::string& predicate, const std::vector<std::string>& args) override {
    return state_.count(ground(predicate, args)) > 0;
  }

  BT::NodeStatus start(const std::string& action, const std::vector<std::string>& args) override {
    const std::string name = ground(action, args);
    const json actions = world_.at("actions");
    if (!actions.contains(name)) {
      return BT::NodeStatus::FAILURE;
    }
    for (const auto& literal : actions.at(name).at("pre").get<std::vector<std::string>>()) {
      const bool negative = !literal.empty() && literal[0] == '~';
      if ((state_.count(negative ? literal.substr(1) : literal) > 0) == negative) {
        return BT::NodeStatus::FAILURE;
      }
    }
    elapsed_[name] = 1;
    return BT::NodeStatus::RUNNING;
  }

  BT::NodeStatus running(const std::string& action, const std::vector<std::string>& args) override {
    const std::string name = ground(action, args);
    if (++elapsed_[name] < 2) {
      return BT::NodeStatus::RUNNING;
    }
    const json& spec = world_.at("actions").at(name);
    for (const auto& atom : spec.at("del").get<std::vector<std::string>>()) {
      state_.erase(atom);
    }
    for (const auto& atom : spec.at("add").get<std::vector<std::string>>()) {
      state_.insert(atom);
    }
    done_.push_back(name);
    return BT::NodeStatus::SUCCESS;
  }

  void halt(const std::string& /*action*/, const std::vector<std::string>& /*args*/) override { ++halted_; }

  std::vector<std::string> done_;
  int halted_ = 0;

 private:
  const json& world_;
  std::set<std::string> state_;
  std::map<std::string, int> elapsed_;
};

const char* text(BT::NodeStatus status) {
  switch (status) {
    case BT::NodeStatus::SUCCESS: return "SUCCESS";
    case BT::NodeStatus::FAILURE: return "FAILURE";
    case BT::NodeStatus::RUNNING: return "RUNNING";
    default: return "IDLE";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: robot WORLD.json TREE.xml...\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  const json world = json::parse(in);
  SimulatedRobot robot(world);
  BT::BehaviorTreeFactory factory;
  obtea::registerNodes(factory, robot);  // once, for every tree below
  for (int i = 2; i < argc; ++i) {
    robot.reset();
    json line = {{"tree", argv[i]}};
    try {
      auto tree = factory.createTreeFromFile(argv[i]);
      BT::NodeStatus status = BT::NodeStatus::RUNNING;
      int ticks = 0;
      while (status == BT::NodeStatus::RUNNING && ticks < 500) {
        status = tree.tickExactlyOnce();
        ++ticks;
      }
      line["status"] = text(status);
      line["ticks"] = ticks;
    } catch (const std::exception& err) {
      line["status"] = "LOAD_ERROR";
      line["error"] = err.what();
    }
    line["done"] = robot.done_;
    line["halted"] = robot.halted_;
    std::cout << line.dump() << std::endl;
  }
  return 0;
}
