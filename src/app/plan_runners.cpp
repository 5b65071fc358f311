// orogen plan's runner files: GNU parallel's script, Slurm's batch and submit scripts, Kubernetes' Indexed
// Jobs (plan_model.hpp; docs/tiles.md "Running a plan").
#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/plan_model.hpp"

namespace orogen::app::plan {
namespace {

// ---- shell words -------------------------------------------------------------------------------------------

bool shellSafe(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_-./,:=+@%").find(c) != std::string_view::npos;
}

// A word with the placeholders kTileI / kTileJ, for a command that computes the tile: literal parts quoted,
// the placeholders as "${I}" and "${J}".
std::string shellWordWithTile(std::string_view s) {
  std::string out, part;
  const auto flush = [&] {
    if (!part.empty()) out += shellQuote(part);
    part.clear();
  };
  for (char c : s) {
    if (c == kTileI || c == kTileJ) {
      flush();
      out += c == kTileI ? "\"${I}\"" : "\"${J}\"";
    } else {
      part += c;
    }
  }
  flush();
  return out.empty() ? "''" : out;
}

std::string q(const fs::path& p);

}  // namespace

std::string shellQuote(std::string_view s) {
  if (!s.empty() && std::all_of(s.begin(), s.end(), shellSafe)) return std::string(s);
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string joinWords(const std::vector<std::string>& words, bool withTile) {
  std::string line;
  for (const std::string& w : words) {
    if (!line.empty()) line += ' ';
    line += withTile ? shellWordWithTile(w) : shellQuote(w);
  }
  return line;
}

// ---- the runners' files ------------------------------------------------------------------------------------

std::string lines(const std::vector<Job>& jobs, bool outputs) {
  std::string s;
  s.reserve(jobs.size() * 200);
  for (const Job& j : jobs) (s += outputs ? j.output : j.command) += '\n';
  return s;
}

namespace {
std::string q(const fs::path& p) { return shellQuote(p.string()); }
}  // namespace

std::string parallelScript(const Plan& p) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
       "# Runs the plan's jobs under GNU parallel (written by orogen plan; docs/tiles.md \"Running a plan\").\n"
       "#   ./run-parallel.sh           run what has not finished: jobs the joblog records as done are skipped,\n"
       "#                               as are jobs whose tile file has gone missing from it (they run again)\n"
       "#   ./run-parallel.sh --check   forget the joblogs: every job runs, and --if-changed skips current tiles\n"
       "#   JOBS=N ./run-parallel.sh    N jobs at once (default: one per core)\n"
       "# Exit 0 when every job succeeded, else non-zero (failed jobs run again on the next run).\n"
       "set -u\n"
       "DIR="
    << q(p.dir) << "\nOROGEN=" << shellQuote(p.orogen)
    << "\n"
       "JOBS=${JOBS:-100%}\n"
       "cd \"$DIR\" || exit 1\n"
       "mkdir -p tiles"
    << (p.tiling.needsSeamPass ? " overlaps" : "")
    << "\n"
       "[ \"${1:-}\" = --check ] && rm -f joblog joblog-seam\n"
       "# Joblog entries (column 1: the job's line number) of jobs whose output file is gone are dropped, so\n"
       "# --resume-failed runs them again.\n"
       "forget_missing() {  # JOBLOG OUTPUTS\n"
       "  [ -f \"$1\" ] || return 0\n"
       "  local k=0 out missing=\" \"\n"
       "  while IFS= read -r out; do\n"
       "    k=$((k + 1))\n"
       "    [ -n \"$out\" ] && [ ! -f \"$out\" ] && missing+=\"$k \"\n"
       "  done < \"$2\"\n"
       "  [ \"$missing\" = \" \" ] && return 0\n"
       "  awk -F'\\t' -v missing=\"$missing\" 'NR == 1 || index(missing, \" \" $1 \" \") == 0' \"$1\" > \"$1.tmp\" &&\n"
       "    mv \"$1.tmp\" \"$1\"\n"
       "}\n"
       "run_pass() {  # JOBLOG JOBS OUTPUTS\n"
       "  forget_missing \"$1\" \"$3\"\n"
       "  parallel --joblog \"$1\" --resume-failed -j \"$JOBS\" < \"$2\"\n"
       "}\n"
       "run_pass joblog jobs_pass1.txt outputs_pass1.txt || { echo \"run-parallel.sh: jobs of pass 1 failed "
       "(see $DIR/joblog)\" >&2; exit 1; }\n";
  if (p.tiling.needsSeamPass)
    s << "# The seam pass needs every tile's overlap and its 8 neighbours': it starts once pass 1 succeeded.\n"
         "run_pass joblog-seam jobs_pass2.txt outputs_pass2.txt || { echo \"run-parallel.sh: jobs of the seam "
         "pass failed (see $DIR/joblog-seam)\" >&2; exit 1; }\n";
  if (p.format == "tif" && p.engine == io::TileEngine::None)
    s << "# Mosaic the tiles by their georeference (orogen stitch, docs/gis.md).\n"
         "\"$OROGEN\" stitch tiles -o world.vrt || exit 1\n";
  s << "exit 0\n";
  return s.str();
}

std::string slurmBatch(const Plan& p) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
       "# One task of an orogen tile plan's job array (written by orogen plan; submit it with submit-slurm.sh).\n"
       "# Task SLURM_ARRAY_TASK_ID runs line SLURM_ARRAY_TASK_ID + 1 of the jobs file given as $1.\n"
       "#SBATCH --job-name=orogen-"
    << p.name << "\n#SBATCH --output=" << (p.dir / "logs" / "slurm-%A_%a.out").string()
    << "\n"
       "set -euo pipefail\n"
       "JOBS_FILE=${1:?usage: sbatch --array=0-K run-slurm.sbatch JOBS_FILE}\n"
       "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$JOBS_FILE\")\n"
       "[ -n \"$line\" ] || { echo \"no job $SLURM_ARRAY_TASK_ID in $JOBS_FILE\" >&2; exit 2; }\n"
       "echo \"task $SLURM_ARRAY_TASK_ID: $line\" >&2\n"
       "exec bash -c \"$line\"\n";
  return s.str();
}

std::string slurmSubmit(const Plan& p) {
  std::ostringstream s;
  const int last = p.jobsPerPass() - 1;
  s << "#!/bin/bash\n"
       "# Submits the plan to Slurm (written by orogen plan; docs/tiles.md \"Running a plan\"): pass 1 as a job\n"
       "# array of one task per tile"
    << (p.tiling.needsSeamPass ? ", then the seam pass as a second array that starts after every task of the\n"
                                 "# first succeeded (--dependency=afterok)"
                               : "")
    << ". Arguments are passed to sbatch (e.g. --partition=P).\n"
       "# Prints the job ids, one a line. Resubmitting skips current tiles (--if-changed in every job).\n"
       "# --mem: the plan's request, tiles.json's memory.request_mib (the largest job's estimate, "
    << p.maxJobBytes << " bytes,\n# the process's base, " << p.baseBytes << ", the coarse range pass, " << p.rangePassBytes
    << ", plus " << kRequestMarginPercent << "%).\n"
       "set -euo pipefail\n"
       "DIR="
    << q(p.dir)
    << "\n"
       "mkdir -p \"$DIR/logs\" \"$DIR/tiles\""
    << (p.tiling.needsSeamPass ? " \"$DIR/overlaps\"" : "")
    << "\n"
       "PASS1=$(sbatch --parsable --array=0-"
    << last << " --mem=" << p.requestMiB()
    << "M \"$@\" \"$DIR/run-slurm.sbatch\" \"$DIR/jobs_pass1.txt\")\n"
       "echo \"${PASS1%%;*}\"\n";
  if (p.tiling.needsSeamPass)
    s << "PASS2=$(sbatch --parsable --array=0-" << last << " --mem=" << p.requestMiB()
      << "M --dependency=afterok:\"${PASS1%%;*}\" \"$@\" \"$DIR/run-slurm.sbatch\" \"$DIR/jobs_pass2.txt\")\n"
         "echo \"${PASS2%%;*}\"\n";
  return s.str();
}

namespace {
std::string k8sName(const std::string& name) {
  std::string n;
  for (char c : name) {
    const char l = char(std::tolower(static_cast<unsigned char>(c)));
    n += (l >= 'a' && l <= 'z') || (l >= '0' && l <= '9') ? l : '-';
  }
  n = n.substr(0, 40);
  while (!n.empty() && n.back() == '-') n.pop_back();
  while (!n.empty() && n.front() == '-') n.erase(n.begin());
  return "orogen-" + (n.empty() ? std::string("world") : n);
}

// The container's command: the tile from the completion index (I = k % N, J = k / N), then the same words as
// the jobs file's line k, with `orogen` from the image. "$$" is Kubernetes' escape for "$" (it expands
// $(VAR) in args itself).
// The pod makes the plan's folders first: the volume need not hold them (a fresh claim, or a plan folder copied
// without its empty folders).
std::string k8sCommand(const Plan& p, int pass) {
  std::string cmd = "set -eu; k=$JOB_COMPLETION_INDEX; I=$$((k % " + std::to_string(p.grid.tilesX) +
                    ")); J=$$((k / " + std::to_string(p.grid.tilesX) + ")); mkdir -p " + q(p.tilesDir()) +
                    (p.tiling.needsSeamPass ? " " + q(p.overlapsDir()) : std::string()) + "; exec orogen ";
  cmd += joinWords(jobWords(p, pass, std::string(1, kTileI), std::string(1, kTileJ)), true);
  return cmd;
}
}  // namespace

std::string k8sJob(const Plan& p, int pass) {
  const std::string name = k8sName(p.name) + (pass == 1 ? "-tiles" : "-seam");
  const int parallelism = std::min(p.jobsPerPass(), 16);
  const std::string mem = std::to_string(p.requestMiB()) + "Mi";
  const auto quoted = [](const std::string& s) { return nlohmann::json(s).dump(); };
  std::ostringstream s;
  s << "# Orogen tile plan '" << p.name << "', " << (pass == 1 ? "pass 1: one pod per tile" : "pass 2: the seam pass")
    << " (written by orogen plan; docs/tiles.md \"Running a plan\").\n"
       "# Completion index k is tile I = k % "
    << p.grid.tilesX << ", J = k / " << p.grid.tilesX << " (line k of jobs_pass" << pass
    << ".txt, from 0).\n"
       "# Memory: the plan's request, tiles.json's memory.request_mib (the largest job's estimate, "
    << p.maxJobBytes << " bytes,\n# the process's base, " << p.baseBytes << ", the coarse range pass, " << p.rangePassBytes
    << ", plus " << kRequestMarginPercent << "%).\n";
  if (pass == 2)
    s << "# Apply it once every pod of " << k8sName(p.name)
      << "-tiles has succeeded (submit-k8s.sh waits for that): each\n# seam job reads its tile's and its 8 "
         "neighbours' overlaps.\n";
  s << "apiVersion: batch/v1\n"
       "kind: Job\n"
       "metadata:\n"
       "  name: "
    << name
    << "\n"
       "  labels:\n"
       "    app: orogen\n"
       "spec:\n"
       "  completionMode: Indexed\n"
       "  completions: "
    << p.jobsPerPass() << "\n  parallelism: " << parallelism << "\n  backoffLimit: " << p.jobsPerPass()
    << "\n"
       "  template:\n"
       "    metadata:\n"
       "      labels:\n"
       "        app: orogen\n"
       "    spec:\n"
       "      restartPolicy: Never\n"
       "      containers:\n"
       "        - name: orogen\n"
       "          # A placeholder: an image with orogen on PATH (built from build.sh's Debian 12 packages).\n"
       "          image: orogen:latest\n"
       "          command: [\"/bin/sh\", \"-c\"]\n"
       "          args:\n"
       "            - "
    << quoted(k8sCommand(p, pass))
    << "\n"
       "          resources:\n"
       "            requests:\n"
       "              memory: "
    << quoted(mem) << "\n              cpu: \"1\"\n            limits:\n              memory: " << quoted(mem)
    << "\n"
       "          volumeMounts:\n"
       "            - name: plan\n"
       "              mountPath: "
    << quoted(p.dir.string())
    << "\n"
       "      volumes:\n"
       "        # A placeholder: storage every pod shares, holding the plan folder at the same path.\n"
       "        - name: plan\n"
       "          persistentVolumeClaim:\n"
       "            claimName: orogen-plan\n";
  return s.str();
}

std::string k8sSubmit(const Plan& p) {
  const std::string tiles = k8sName(p.name) + "-tiles", seam = k8sName(p.name) + "-seam";
  std::ostringstream s;
  s << "#!/bin/bash\n"
       "# Applies the plan's Kubernetes Jobs (written by orogen plan; docs/tiles.md \"Running a plan\"): the tiles"
    << (p.tiling.needsSeamPass ? ", then, once they all succeeded, the seam pass" : "")
    << ",\n"
       "# waiting for each Job to complete or fail (kubectl get, every POLL seconds, default 10). Exit 0 when\n"
       "# every Job completed; 1 when one failed (the seam pass is not applied after a failed pass 1) or when\n"
       "# its status cannot be read 6 times in a row.\n"
       "set -euo pipefail\n"
       "DIR="
    << q(p.dir)
    << "\n"
       "POLL=${POLL:-10}\n"
       "# wait_job NAME: until its Complete or Failed condition is True.\n"
       "wait_job() {\n"
       "  local state errors=0\n"
       "  while :; do\n"
       "    if state=$(kubectl get \"job/$1\" -o 'jsonpath={.status.conditions[?(@.status==\"True\")].type}'); then\n"
       "      errors=0\n"
       "      case \" $state \" in\n"
       "        *\" Failed \"*) echo \"submit-k8s.sh: job/$1 failed (kubectl describe job/$1; kubectl logs job/$1)\" >&2; return 1 ;;\n"
       "        *\" Complete \"*) echo \"submit-k8s.sh: job/$1 complete\" >&2; return 0 ;;\n"
       "      esac\n"
       "    else\n"
       "      errors=$((errors + 1))\n"
       "      [ \"$errors\" -lt 6 ] || { echo \"submit-k8s.sh: cannot read the status of job/$1\" >&2; return 1; }\n"
       "    fi\n"
       "    sleep \"$POLL\"\n"
       "  done\n"
       "}\n"
       "kubectl apply -f \"$DIR/job.yaml\"\n"
       "wait_job "
    << tiles << " || exit 1\n";
  if (p.tiling.needsSeamPass)
    s << "kubectl apply -f \"$DIR/job-seam.yaml\"\nwait_job " << seam << " || exit 1\n";
  s << "exit 0\n";
  return s.str();
}

}  // namespace orogen::app::plan
