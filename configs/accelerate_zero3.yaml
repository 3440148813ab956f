# accelerate + DeepSpeed ZeRO-3 for the paper's setting (8 GPUs, global batch 512, lr 1e-5 cosine).
# Launch (see README, "Training at the paper's scale"):
#   accelerate launch --config_file configs/accelerate_zero3.yaml -m mage_cli train build/useappliance \
#     --base /models/Qwen2.5-VL-7B-Instruct --bf16 --observation image --manual digest,pages \
#     --batch-size 512 --grad-accum 8 --lr 1e-5 --warmup 30 --steps 3000 --out runs/applianceplan-7b
# --batch-size is the global batch per optimizer step, split over the processes and into
# --grad-accum micro-batches: 512 = 8 processes x 8 micro-batches x 8 samples.
compute_environment: LOCAL_MACHINE
distributed_type: DEEPSPEED
deepspeed_config:
  deepspeed_config_file: configs/ds_zero3.json
  zero3_init_flag: true
machine_rank: 0
main_training_function: main
num_machines: 1
num_processes: 8
rdzv_backend: static
same_network: true
use_cpu: false
