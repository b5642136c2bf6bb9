format: pipetool/scene-1
name: room_0024
cell: 0.1
room: [5.6, 9.8, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.5]
- kind: column
  min: [0.0, 9.3, 0.0]
  max: [0.5, 9.8, 3.5]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.5, 4.8, 3.5]
- kind: column
  min: [5.1, 0.0, 0.0]
  max: [5.6, 0.5, 3.5]
- kind: column
  min: [5.1, 9.3, 0.0]
  max: [5.6, 9.8, 3.5]
- kind: column
  min: [5.1, 4.3, 0.0]
  max: [5.6, 4.8, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [5.6, 0.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 9.4, 2.9]
  max: [5.6, 9.8, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.4, 9.8, 3.5]
  role: main
- kind: beam
  min: [5.2, 0.0, 2.9]
  max: [5.6, 9.8, 3.5]
  role: main
- kind: beam
  min: [0.0, 4.3, 2.9]
  max: [5.6, 4.7, 3.5]
  role: main
- kind: beam
  min: [0.0, 2.5, 3.1]
  max: [5.6, 2.7, 3.5]
  role: secondary
- kind: beam
  min: [0.0, 5.9, 3.1]
  max: [5.6, 6.1, 3.5]
  role: secondary
pipes:
- id: p1
  start: [5.6, 5.85, 0.25]
  end: [1.95, 0.0, 1.95]
  diameter: 0.1
