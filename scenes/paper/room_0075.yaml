format: pipetool/scene-1
name: room_0075
cell: 0.1
room: [8.6, 5.1, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.8]
- kind: column
  min: [0.0, 4.7, 0.0]
  max: [0.4, 5.1, 3.8]
- kind: column
  min: [8.2, 0.0, 0.0]
  max: [8.6, 0.4, 3.8]
- kind: column
  min: [8.2, 4.7, 0.0]
  max: [8.6, 5.1, 3.8]
- kind: column
  min: [4.0, 0.0, 0.0]
  max: [4.4, 0.4, 3.8]
- kind: column
  min: [4.0, 4.7, 0.0]
  max: [4.4, 5.1, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [8.6, 0.4, 3.8]
  role: main
- kind: beam
  min: [0.0, 4.7, 3.0]
  max: [8.6, 5.1, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.4, 5.1, 3.8]
  role: main
- kind: beam
  min: [8.2, 0.0, 3.0]
  max: [8.6, 5.1, 3.8]
  role: main
- kind: beam
  min: [4.0, 0.0, 3.0]
  max: [4.4, 5.1, 3.8]
  role: main
- kind: beam
  min: [0.0, 2.3, 3.3]
  max: [8.6, 2.5, 3.8]
  role: secondary
pipes:
- id: p1
  start: [8.6, 1.25, 0.85]
  end: [0.45, 5.1, 2.75]
  diameter: 0.1
