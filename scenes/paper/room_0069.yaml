format: pipetool/scene-1
name: room_0069
cell: 0.1
room: [8.4, 6.6, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.8]
- kind: column
  min: [0.0, 6.1, 0.0]
  max: [0.5, 6.6, 2.8]
- kind: column
  min: [7.9, 0.0, 0.0]
  max: [8.4, 0.5, 2.8]
- kind: column
  min: [7.9, 6.1, 0.0]
  max: [8.4, 6.6, 2.8]
- kind: column
  min: [3.6, 0.0, 0.0]
  max: [4.1, 0.5, 2.8]
- kind: column
  min: [3.6, 6.1, 0.0]
  max: [4.1, 6.6, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [8.4, 0.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 6.2, 2.0]
  max: [8.4, 6.6, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [0.4, 6.6, 2.8]
  role: main
- kind: beam
  min: [8.0, 0.0, 2.0]
  max: [8.4, 6.6, 2.8]
  role: main
- kind: beam
  min: [3.6, 0.0, 2.0]
  max: [4.0, 6.6, 2.8]
  role: main
- kind: beam
  min: [2.0, 0.0, 2.2]
  max: [2.2, 6.6, 2.8]
  role: secondary
- kind: beam
  min: [4.5, 0.0, 2.2]
  max: [4.7, 6.6, 2.8]
  role: secondary
pipes:
- id: p1
  start: [0.0, 1.75, 0.85]
  end: [2.45, 0.0, 0.45]
  diameter: 0.1
