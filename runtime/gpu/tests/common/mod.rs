//! What the prelude tests share: the adapter (or why there is none), and one dispatch of a kernel of their own
//! over an input buffer, with the texture buffer bound when they give one.

use std::sync::OnceLock;

use gpu::GpuContext;
use wgpu::util::DeviceExt;

/// The adapter, or `None` after printing why (the tests then pass without running).
pub fn context() -> Option<&'static GpuContext> {
    static CTX: OnceLock<Option<GpuContext>> = OnceLock::new();
    CTX.get_or_init(|| match GpuContext::new() {
        Ok(ctx) => Some(ctx),
        Err(e) => {
            println!("skipped: {e}");
            None
        }
    })
    .as_ref()
}

/// A kernel reading `rsl_in` and writing one float per point to `rsl_out`: the prelude, then `main` whose body
/// is `body` (it sees `i`, the point, after `rsl_n` is set and out-of-range invocations return).
pub fn kernel_source(body: &str) -> String {
    format!(
        "{}\n@compute @workgroup_size(64)\nfn main(@builtin(global_invocation_id) gid: vec3u) {{\n    \
         rsl_n = arrayLength(&rsl_out);\n    let i = gid.x;\n    if (i >= rsl_n) {{\n        return;\n    }}\n{body}}}\n",
        wgsl::prelude()
    )
}

/// Validates and runs `source` over `n` points: `input` at `@binding(0)`, `textures` at `@binding(3)` when
/// given; the `n` floats of `@binding(2)`.
pub fn run(ctx: &GpuContext, source: &str, input: &[f32], textures: Option<&[f32]>, n: usize) -> Vec<f32> {
    wgsl::validate(source).unwrap_or_else(|e| panic!("{e}"));
    let device = &ctx.device;
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("prelude test"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: None,
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let storage = |data: &[f32]| {
        let bytes: Vec<u8> = data.iter().flat_map(|x| x.to_le_bytes()).collect();
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: &bytes,
            usage: wgpu::BufferUsages::STORAGE,
        })
    };
    let input = storage(input);
    let textures = textures.map(storage);
    let size = (n * 4) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut entries = vec![
        wgpu::BindGroupEntry { binding: 0, resource: input.as_entire_binding() },
        wgpu::BindGroupEntry { binding: 2, resource: output.as_entire_binding() },
    ];
    if let Some(t) = &textures {
        entries.push(wgpu::BindGroupEntry { binding: 3, resource: t.as_entire_binding() });
    }
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(n.div_ceil(64) as u32, 1, 1);
    }
    encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
    ctx.queue.submit([encoder.finish()]);
    readback.slice(..).map_async(wgpu::MapMode::Read, |r| r.expect("mapping the outputs"));
    device.poll(wgpu::PollType::wait_indefinitely()).expect("waiting for the GPU");
    let view = readback.slice(..).get_mapped_range().expect("mapped");
    view.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect()
}

/// Whether a GPU answer is the CPU's: the same bits, or both NaN.
#[allow(dead_code, reason = "shared by the test binaries that compare lookups bit for bit, not by all")]
pub fn same_bits(gpu: f32, cpu: f32) -> bool {
    gpu.to_bits() == cpu.to_bits() || (gpu.is_nan() && cpu.is_nan())
}
