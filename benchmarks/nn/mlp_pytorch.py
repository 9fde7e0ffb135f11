#!/usr/bin/python3
"""PyTorch peer of mlp_benchmark.cpp: the same MLP training step (23 -> H -> H -> 1, ReLU, MSE,
Adam) and a bare n^3 float matrix product, one thread. Prints one line per case:
name  CPU microseconds per iteration  GFLOP/s
CPU time (process_time), like Google Benchmark's CPU column, so that other load on the machine
affects both sides alike."""
import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import torch  # noqa: E402

torch.set_num_threads(1)


def step_flops(sizes, batch):
    total = 0.0
    for layer, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        total += 2.0 * a * b * batch * (2.0 if layer == 0 else 3.0)
    return total


def timed(fn, min_seconds):
    for _ in range(20):
        fn()
    iterations, start = 0, time.process_time()
    while True:
        for _ in range(50):
            fn()
        iterations += 50
        elapsed = time.process_time() - start
        if elapsed >= min_seconds:
            return elapsed / iterations


def main():
    min_seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    torch.manual_seed(1)
    for hidden, batch in [(64, 100), (256, 256)]:
        sizes = [23, hidden, hidden, 1]
        net = torch.nn.Sequential(torch.nn.Linear(23, hidden), torch.nn.ReLU(),
                                  torch.nn.Linear(hidden, hidden), torch.nn.ReLU(),
                                  torch.nn.Linear(hidden, 1))
        opt = torch.optim.Adam(net.parameters(), lr=1e-3)
        x = torch.rand(batch, 23) * 2 - 1
        target = torch.rand(batch, 1) * 2 - 1

        def train_step():
            opt.zero_grad()
            loss = torch.nn.functional.mse_loss(net(x), target)
            loss.backward()
            opt.step()

        seconds = timed(train_step, min_seconds)
        print(f"torch_MlpTrainStep/{hidden}/{batch} {seconds * 1e6:.2f} "
              f"{step_flops(sizes, batch) / seconds * 1e-9:.2f}")

        def predict():
            with torch.no_grad():
                net(x)

        seconds = timed(predict, min_seconds)
        print(f"torch_MlpPredict/{hidden}/{batch} {seconds * 1e6:.2f} -")
    # DAC discriminator update: (z, z') with z of size 3, 256-256 tanh, 100 + 100 samples,
    # cross-entropy + 10 * gradient penalty through autograd's double backward, Adam.
    dim, batch = 3, 100
    disc = torch.nn.Sequential(torch.nn.Linear(2 * dim, 256), torch.nn.Tanh(),
                               torch.nn.Linear(256, 256), torch.nn.Tanh(), torch.nn.Linear(256, 1))
    for module in disc:
        if isinstance(module, torch.nn.Linear):
            torch.nn.init.orthogonal_(module.weight)
            torch.nn.init.zeros_(module.bias)
    disc_opt = torch.optim.Adam(disc.parameters(), lr=1e-3)
    expert, policy = torch.rand(batch, 2 * dim) * 2 - 1, torch.rand(batch, 2 * dim) * 2 - 1
    bce = torch.nn.functional.binary_cross_entropy_with_logits

    def disc_update():
        disc_opt.zero_grad()
        loss = bce(disc(expert), torch.ones(batch, 1)) + bce(disc(policy), torch.zeros(batch, 1))
        a = torch.rand(batch, 1)
        mixed = (a * policy + (1 - a) * expert).requires_grad_(True)
        grad, = torch.autograd.grad(disc(mixed).sum(), mixed, create_graph=True)
        loss = loss + 10.0 * ((grad.norm(dim=1) - 1) ** 2).mean()
        loss.backward()
        disc_opt.step()

    seconds = timed(disc_update, min_seconds)
    print(f"torch_DiscriminatorUpdate/{batch} {seconds * 1e6:.2f} -")
    for n in (64, 256):
        a, b = torch.rand(n, n), torch.rand(n, n)
        c = torch.empty(n, n)
        seconds = timed(lambda: torch.mm(a, b, out=c), min_seconds)
        print(f"torch_Gemm/{n} {seconds * 1e6:.2f} {2.0 * n ** 3 / seconds * 1e-9:.2f}")
    print(f"# torch {torch.__version__}, threads {torch.get_num_threads()}, "
          f"BLAS: {'OpenBLAS' if 'openblas' in torch.__config__.show().lower() else 'see torch config'}")


if __name__ == "__main__":
    main()
