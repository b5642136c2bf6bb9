format: pipetool/scene-1
name: room_0036
cell: 0.1
room: [5.9, 9.3, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 4.0]
- kind: column
  min: [0.0, 8.6, 0.0]
  max: [0.7, 9.3, 4.0]
- kind: column
  min: [0.0, 4.8, 0.0]
  max: [0.7, 5.5, 4.0]
- kind: column
  min: [5.2, 0.0, 0.0]
  max: [5.9, 0.7, 4.0]
- kind: column
  min: [5.2, 8.6, 0.0]
  max: [5.9, 9.3, 4.0]
- kind: column
  min: [5.2, 4.8, 0.0]
  max: [5.9, 5.5, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [5.9, 0.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 9.0, 3.3]
  max: [5.9, 9.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [0.3, 9.3, 4.0]
  role: main
- kind: beam
  min: [5.6, 0.0, 3.3]
  max: [5.9, 9.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 5.0, 3.3]
  max: [5.9, 5.3, 4.0]
  role: main
- kind: beam
  min: [2.0, 0.0, 3.7]
  max: [2.2, 9.3, 4.0]
  role: secondary
- kind: beam
  min: [4.5, 0.0, 3.7]
  max: [4.7, 9.3, 4.0]
  role: secondary
pipes:
- id: p1
  start: [0.0, 5.75, 2.15]
  end: [4.75, 9.3, 2.85]
  diameter: 0.1
