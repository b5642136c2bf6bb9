format: pipetool/scene-1
name: room_0070
cell: 0.1
room: [8.4, 5.7, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.6]
- kind: column
  min: [0.0, 5.0, 0.0]
  max: [0.7, 5.7, 3.6]
- kind: column
  min: [7.7, 0.0, 0.0]
  max: [8.4, 0.7, 3.6]
- kind: column
  min: [7.7, 5.0, 0.0]
  max: [8.4, 5.7, 3.6]
- kind: column
  min: [4.1, 0.0, 0.0]
  max: [4.8, 0.7, 3.6]
- kind: column
  min: [4.1, 5.0, 0.0]
  max: [4.8, 5.7, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [8.4, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 5.3, 2.9]
  max: [8.4, 5.7, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.4, 5.7, 3.6]
  role: main
- kind: beam
  min: [8.0, 0.0, 2.9]
  max: [8.4, 5.7, 3.6]
  role: main
- kind: beam
  min: [4.2, 0.0, 2.9]
  max: [4.6, 5.7, 3.6]
  role: main
- kind: beam
  min: [0.0, 2.8, 3.3]
  max: [8.4, 3.1, 3.6]
  role: secondary
pipes:
- id: p1
  start: [3.05, 5.7, 1.25]
  end: [8.4, 1.95, 2.35]
  diameter: 0.1
