format: pipetool/scene-1
name: room_0035
cell: 0.1
room: [8.5, 5.2, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 2.8]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.4, 5.2, 2.8]
- kind: column
  min: [8.1, 0.0, 0.0]
  max: [8.5, 0.4, 2.8]
- kind: column
  min: [8.1, 4.8, 0.0]
  max: [8.5, 5.2, 2.8]
- kind: column
  min: [4.4, 0.0, 0.0]
  max: [4.8, 0.4, 2.8]
- kind: column
  min: [4.4, 4.8, 0.0]
  max: [4.8, 5.2, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [8.5, 0.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.0]
  max: [8.5, 5.2, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [0.3, 5.2, 2.8]
  role: main
- kind: beam
  min: [8.2, 0.0, 2.0]
  max: [8.5, 5.2, 2.8]
  role: main
- kind: beam
  min: [4.5, 0.0, 2.0]
  max: [4.8, 5.2, 2.8]
  role: main
- kind: beam
  min: [0.0, 2.3, 2.4]
  max: [8.5, 2.5, 2.8]
  role: secondary
pipes:
- id: p1
  start: [0.0, 1.65, 0.45]
  end: [5.85, 5.2, 1.55]
  diameter: 0.1
