format: pipetool/scene-1
name: room_0064
cell: 0.1
room: [8.3, 5.9, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.0]
- kind: column
  min: [0.0, 5.5, 0.0]
  max: [0.4, 5.9, 3.0]
- kind: column
  min: [7.9, 0.0, 0.0]
  max: [8.3, 0.4, 3.0]
- kind: column
  min: [7.9, 5.5, 0.0]
  max: [8.3, 5.9, 3.0]
- kind: column
  min: [4.2, 0.0, 0.0]
  max: [4.6, 0.4, 3.0]
- kind: column
  min: [4.2, 5.5, 0.0]
  max: [4.6, 5.9, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [8.3, 0.3, 3.0]
  role: main
- kind: beam
  min: [0.0, 5.6, 2.4]
  max: [8.3, 5.9, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [0.3, 5.9, 3.0]
  role: main
- kind: beam
  min: [8.0, 0.0, 2.4]
  max: [8.3, 5.9, 3.0]
  role: main
- kind: beam
  min: [4.3, 0.0, 2.4]
  max: [4.6, 5.9, 3.0]
  role: main
- kind: beam
  min: [2.9, 0.0, 2.6]
  max: [3.1, 5.9, 3.0]
  role: secondary
- kind: beam
  min: [6.0, 0.0, 2.6]
  max: [6.2, 5.9, 3.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 3.15, 2.05]
  end: [8.3, 3.35, 0.95]
  diameter: 0.1
