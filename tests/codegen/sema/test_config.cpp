// Unit tests of stage 3, configurations (config.cpp): the task table and program instances.
#include <string>
#include <vector>

#include "sema_helpers.hpp"
#include "stage3_sema/types.hpp"

namespace stc::test {
namespace {

// ---------------------------------------------------------------- the task table

const char* kProgramTypes = R"(PROGRAM P_Main
VAR_INPUT In : INT; END_VAR
VAR_OUTPUT Out : INT; END_VAR
Out := In + 1;
END_PROGRAM
PROGRAM P_Aux
VAR n : INT; END_VAR
n := n + 1;
END_PROGRAM
)";

const char* kConfig = R"(CONFIGURATION Cfg
  VAR_GLOBAL g_in : INT; g_out : INT; g_trig : BOOL; END_VAR
  RESOURCE Res ON PLC
    TASK Fast(INTERVAL := T#1ms, PRIORITY := 1);
    TASK Slow(PRIORITY := 5, INTERVAL := T#100ms);
    TASK Event(SINGLE := g_trig, PRIORITY := 3);
    PROGRAM Main WITH Fast : P_Main(In := g_in, Out => g_out);
    PROGRAM Aux WITH Slow : P_Aux;
    PROGRAM Free : P_Aux;
    PROGRAM OnEvent WITH Event : P_Aux;
  END_RESOURCE
END_CONFIGURATION
)";

TEST(SemaTasks, TaskTableModel) {
  Checked c = check_sources({{"progs.st", kProgramTypes}, {"cfg.st", kConfig}});
  ASSERT_TRUE(c.ok) << c.rendered();
  ASSERT_EQ(c.project().configs.size(), 1u);
  const ConfigModel& m = c.project().configs[0];
  EXPECT_EQ(m.decl->name, "Cfg");
  ASSERT_EQ(m.tasks.size(), 3u);
  EXPECT_EQ(m.tasks[0].name, "Fast");
  EXPECT_EQ(m.tasks[0].interval_ns, 1000000);
  EXPECT_EQ(m.tasks[0].priority, 1);
  EXPECT_EQ(m.tasks[0].single, nullptr);
  EXPECT_EQ(m.tasks[1].name, "Slow");
  EXPECT_EQ(m.tasks[1].interval_ns, 100000000);
  EXPECT_EQ(m.tasks[1].priority, 5);
  EXPECT_EQ(m.tasks[2].name, "Event");
  EXPECT_EQ(m.tasks[2].interval_ns, 0);
  EXPECT_EQ(m.tasks[2].priority, 3);
  ASSERT_NE(m.tasks[2].single, nullptr);
  EXPECT_EQ(m.tasks[2].single, c.global("g_trig"));
}

TEST(SemaTasks, ProgramInstances) {
  Checked c = check_sources({{"progs.st", kProgramTypes}, {"cfg.st", kConfig}});
  ASSERT_TRUE(c.ok) << c.rendered();
  const ConfigModel& m = c.project().configs[0];
  ASSERT_EQ(m.programs.size(), 4u);
  EXPECT_EQ(m.programs[0].decl->name, "Main");
  EXPECT_EQ(m.programs[0].type, c.pou("P_Main"));
  EXPECT_EQ(m.programs[0].task, 0);
  EXPECT_EQ(m.programs[1].type, c.pou("P_Aux"));
  EXPECT_EQ(m.programs[1].task, 1);
  EXPECT_EQ(m.programs[2].task, -1);  // no WITH: the default free-running task
  EXPECT_EQ(m.programs[3].task, 2);
  // Connections: parameter and argument, both directions.
  ASSERT_EQ(m.programs[0].connections.size(), 2u);
  EXPECT_EQ(m.programs[0].connections[0].first->name, "In");
  EXPECT_EQ(m.programs[0].connections[0].second->value->sym, c.global("g_in"));
  EXPECT_EQ(m.programs[0].connections[1].first->name, "Out");
  EXPECT_TRUE(m.programs[0].connections[1].second->is_output);
  EXPECT_EQ(m.programs[0].connections[1].second->value->sym, c.global("g_out"));
  EXPECT_TRUE(m.programs[1].connections.empty());
}

TEST(SemaTasks, TaskErrors) {
  Checked c = check_sources({{"progs.st", kProgramTypes},
                             {"cfg.st", R"(CONFIGURATION Cfg
  VAR_GLOBAL n : INT; END_VAR
  TASK NoPrio(INTERVAL := T#1ms);
  TASK NoTrigger(PRIORITY := 1);
  TASK BadInterval(INTERVAL := 5, PRIORITY := 1);
  TASK Negative(INTERVAL := T#-1s, PRIORITY := 1);
  TASK BadSingle(SINGLE := n, PRIORITY := 1);
  TASK NoPrio(INTERVAL := T#2ms, PRIORITY := 2);
  PROGRAM A WITH Missing : P_Aux;
  PROGRAM B : P_Nope;
  PROGRAM A : P_Aux;
END_CONFIGURATION
)"}});
  EXPECT_FALSE(c.ok);
  std::vector<std::pair<uint32_t, std::string>> got;
  for (const Diagnostic* d : c.errors()) got.push_back({d->loc.line, d->message});
  std::vector<std::pair<uint32_t, std::string>> want = {
      {3, "TASK 'NoPrio' needs a PRIORITY"},
      {4, "TASK 'NoTrigger' needs an INTERVAL or a SINGLE trigger"},
      {5, "INTERVAL must be a TIME literal"},
      {6, "INTERVAL must be positive"},
      {7, "SINGLE must be a BOOL variable"},
      {8, "duplicate declaration of 'NoPrio'"},
      {9, "unknown task 'Missing'"},
      {10, "unknown program type 'P_Nope'"},
      {11, "duplicate declaration of 'A'"},
  };
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want) << c.rendered();
}

TEST(SemaTasks, ProgramsCannotBeInstantiatedInPous) {
  Checked c = check_sources({{"progs.st", kProgramTypes},
                             {"fb.st", "FUNCTION_BLOCK FB\nVAR p : P_Aux; END_VAR\nEND_FUNCTION_BLOCK\n"}});
  EXPECT_EQ(c.single_error().message, "a program cannot be instantiated inside a POU");
}

}  // namespace
}  // namespace stc::test
