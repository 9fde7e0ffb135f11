#!/usr/bin/env bash
# Set-up of the slurm tests: installs Debian's Slurm (slurmctld, slurmd, the client commands) and
# MUNGE if they are absent. Exits 77 (CTest's skip) with a message when they are absent and this
# is not root, so a developer without root sees a skip, not a failure; CI runs as root.
set -euo pipefail
have() { command -v slurmctld && command -v slurmd && command -v sbatch && command -v munged; }
if have > /dev/null; then
  echo "slurm $(sbatch --version | cut -d' ' -f2) and munge are installed"
  exit 0
fi
if [[ "$(id -u)" -ne 0 ]]; then
  echo "SKIP: Slurm or MUNGE is not installed and this is not root: as root, apt-get install slurm-wlm munge"
  exit 77
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
# Without recommends: the daemons and commands, not the plugins' development files.
apt-get install -y -q --no-install-recommends slurm-wlm munge
have > /dev/null || { echo "install_slurm.sh: the packages installed but a command is missing" >&2; exit 1; }
echo "installed slurm $(sbatch --version | cut -d' ' -f2) and munge"
