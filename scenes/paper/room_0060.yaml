format: pipetool/scene-1
name: room_0060
cell: 0.1
room: [8.3, 9.5, 3.7]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.7]
- kind: column
  min: [0.0, 8.9, 0.0]
  max: [0.6, 9.5, 3.7]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.6, 4.9, 3.7]
- kind: column
  min: [7.7, 0.0, 0.0]
  max: [8.3, 0.6, 3.7]
- kind: column
  min: [7.7, 8.9, 0.0]
  max: [8.3, 9.5, 3.7]
- kind: column
  min: [7.7, 4.3, 0.0]
  max: [8.3, 4.9, 3.7]
- kind: column
  min: [3.5, 0.0, 0.0]
  max: [4.1, 0.6, 3.7]
- kind: column
  min: [3.5, 8.9, 0.0]
  max: [4.1, 9.5, 3.7]
- kind: column
  min: [3.5, 4.3, 0.0]
  max: [4.1, 4.9, 3.7]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [8.3, 0.4, 3.7]
  role: main
- kind: beam
  min: [0.0, 9.1, 3.0]
  max: [8.3, 9.5, 3.7]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.4, 9.5, 3.7]
  role: main
- kind: beam
  min: [7.9, 0.0, 3.0]
  max: [8.3, 9.5, 3.7]
  role: main
- kind: beam
  min: [3.6, 0.0, 3.0]
  max: [4.0, 9.5, 3.7]
  role: main
- kind: beam
  min: [0.0, 4.4, 3.0]
  max: [8.3, 4.8, 3.7]
  role: main
- kind: beam
  min: [2.2, 0.0, 3.4]
  max: [2.5, 9.5, 3.7]
  role: secondary
- kind: beam
  min: [4.4, 0.0, 3.4]
  max: [4.7, 9.5, 3.7]
  role: secondary
- kind: beam
  min: [7.2, 0.0, 3.4]
  max: [7.5, 9.5, 3.7]
  role: secondary
pipes:
- id: p1
  start: [8.3, 5.95, 1.05]
  end: [5.45, 0.0, 1.25]
  diameter: 0.1
