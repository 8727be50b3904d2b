//! [`InstanceBuffer`]: a GPU vertex buffer of per-instance data, sized with headroom and
//! rewritten in place each frame with `queue.write_buffer`. It grows (doubling) only when a
//! frame needs more than it has ever held, so after warm-up no frame allocates; and
//! [`QuadLayer`], such a buffer drawn as quads with a shared pipeline (the shape and text layers
//! of every view's overlay).

use std::marker::PhantomData;

/// A growable instance buffer of `T`.
#[derive(Debug)]
pub struct InstanceBuffer<T: bytemuck::Pod> {
    buffer: wgpu::Buffer,
    capacity: usize,
    len: usize,
    label: &'static str,
    _marker: PhantomData<T>,
}

impl<T: bytemuck::Pod> InstanceBuffer<T> {
    /// A buffer for `capacity` instances.
    pub fn new(device: &wgpu::Device, label: &'static str, capacity: usize) -> Self {
        let capacity = capacity.max(1);
        InstanceBuffer {
            buffer: Self::create(device, label, capacity),
            capacity,
            len: 0,
            label,
            _marker: PhantomData,
        }
    }

    fn create(device: &wgpu::Device, label: &'static str, capacity: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (capacity * std::mem::size_of::<T>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Replaces the contents with `data`, growing the buffer first if it is too small.
    pub fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: &[T]) {
        if data.len() > self.capacity {
            self.capacity = data.len().next_power_of_two();
            self.buffer = Self::create(device, self.label, self.capacity);
        }
        if !data.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(data));
        }
        self.len = data.len();
    }

    /// Number of instances uploaded by the last [`Self::upload`].
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the last upload was empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// How many instances fit without growing.
    pub fn capacity(&self) -> usize {
        self.capacity
    }

    /// Draws each uploaded instance as a 4-vertex triangle strip with `pipeline` and
    /// `bind_group` at group 0 (nothing when the last upload was empty): how the shapes and
    /// the text draw.
    pub fn draw_quads(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipeline: &wgpu::RenderPipeline,
        bind_group: &wgpu::BindGroup,
    ) {
        if self.is_empty() {
            return;
        }
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.set_vertex_buffer(0, self.slice());
        pass.draw(0..4, 0..self.len as u32);
    }

    /// The part of the buffer holding the uploaded instances.
    pub fn slice(&self) -> wgpu::BufferSlice<'_> {
        self.buffer
            .slice(..(self.len.max(1) * std::mem::size_of::<T>()) as u64)
    }
}

/// A view's instances of one kind on the GPU, each drawn as a quad: the shared pipeline and
/// bind group of that kind, and the view's own [`InstanceBuffer`] (room for 2048 instances
/// before it ever grows).
#[derive(Debug)]
pub struct QuadLayer<T: bytemuck::Pod> {
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    buffer: InstanceBuffer<T>,
}

impl<T: bytemuck::Pod> QuadLayer<T> {
    /// A layer drawing with `pipeline` and `bind_group` (at group 0).
    pub fn new(
        device: &wgpu::Device,
        label: &'static str,
        pipeline: &wgpu::RenderPipeline,
        bind_group: &wgpu::BindGroup,
    ) -> Self {
        QuadLayer {
            pipeline: pipeline.clone(),
            bind_group: bind_group.clone(),
            buffer: InstanceBuffer::new(device, label, 2048),
        }
    }

    /// Uploads this frame's instances (in place, unless they outgrow every earlier frame).
    pub fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, instances: &[T]) {
        self.buffer.upload(device, queue, instances);
    }

    /// Draws the uploaded instances.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.buffer
            .draw_quads(pass, &self.pipeline, &self.bind_group);
    }
}
