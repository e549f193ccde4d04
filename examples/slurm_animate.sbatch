#!/bin/bash
# One animation spread over a Slurm job array: array task K draws share K of N (a contiguous
# block of frames) into a folder on a shared file system. Submit, then make the video once
# every task has finished:
#   jobid=$(sbatch --parsable --array=0-15 examples/slurm_animate.sbatch scene.toml frames/)
#   sbatch --dependency=afterok:$jobid --wrap 'rotviz animate scene.toml -o frames/ --resume --video clip.mp4'
# A task that was cancelled or failed leaves only complete frames; the --resume step redraws
# what is missing. Without Slurm, the same script runs one task by hand:
#   SLURM_ARRAY_TASK_ID=3 SLURM_ARRAY_TASK_COUNT=16 bash examples/slurm_animate.sbatch scene.toml frames/
#SBATCH --job-name=rotviz-frames
#SBATCH --cpus-per-task=2
#SBATCH --mem=1G
#SBATCH --time=00:30:00
set -euo pipefail
scene=${1:?usage: sbatch --array=0-N examples/slurm_animate.sbatch SCENE OUT_DIR}
out=${2:?usage: sbatch --array=0-N examples/slurm_animate.sbatch SCENE OUT_DIR}
exec rotviz animate "$scene" -o "$out" -q \
  --shard "${SLURM_ARRAY_TASK_ID:?not in a job array}/${SLURM_ARRAY_TASK_COUNT:?not in a job array}" \
  --shard-layout contiguous
