format: pipetool/scene-1
name: room_0052
cell: 0.1
room: [5.5, 9.8, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.0]
- kind: column
  min: [0.0, 9.2, 0.0]
  max: [0.6, 9.8, 3.0]
- kind: column
  min: [0.0, 5.0, 0.0]
  max: [0.6, 5.6, 3.0]
- kind: column
  min: [4.9, 0.0, 0.0]
  max: [5.5, 0.6, 3.0]
- kind: column
  min: [4.9, 9.2, 0.0]
  max: [5.5, 9.8, 3.0]
- kind: column
  min: [4.9, 5.0, 0.0]
  max: [5.5, 5.6, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [5.5, 0.4, 3.0]
  role: main
- kind: beam
  min: [0.0, 9.4, 2.4]
  max: [5.5, 9.8, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [0.4, 9.8, 3.0]
  role: main
- kind: beam
  min: [5.1, 0.0, 2.4]
  max: [5.5, 9.8, 3.0]
  role: main
- kind: beam
  min: [0.0, 5.1, 2.4]
  max: [5.5, 5.5, 3.0]
  role: main
- kind: beam
  min: [0.0, 3.4, 2.7]
  max: [5.5, 3.7, 3.0]
  role: secondary
- kind: beam
  min: [0.0, 5.7, 2.7]
  max: [5.5, 6.0, 3.0]
  role: secondary
- kind: beam
  min: [0.0, 8.6, 2.7]
  max: [5.5, 8.9, 3.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 1.85, 1.05]
  end: [5.5, 4.65, 0.45]
  diameter: 0.1
