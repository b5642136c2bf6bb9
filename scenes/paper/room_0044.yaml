format: pipetool/scene-1
name: room_0044
cell: 0.1
room: [5.2, 6.7, 3.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.9]
- kind: column
  min: [0.0, 6.1, 0.0]
  max: [0.6, 6.7, 3.9]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.2, 0.6, 3.9]
- kind: column
  min: [4.6, 6.1, 0.0]
  max: [5.2, 6.7, 3.9]
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [5.2, 0.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 6.3, 3.1]
  max: [5.2, 6.7, 3.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [0.4, 6.7, 3.9]
  role: main
- kind: beam
  min: [4.8, 0.0, 3.1]
  max: [5.2, 6.7, 3.9]
  role: main
- kind: beam
  min: [0.0, 3.2, 3.5]
  max: [5.2, 3.4, 3.9]
  role: secondary
- kind: beam
  min: [0.0, 5.6, 3.5]
  max: [5.2, 5.8, 3.9]
  role: secondary
pipes:
- id: p1
  start: [0.0, 1.95, 2.05]
  end: [5.2, 5.45, 0.75]
  diameter: 0.1
