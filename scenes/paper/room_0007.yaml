format: pipetool/scene-1
name: room_0007
cell: 0.1
room: [5.4, 9.3, 2.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.8]
- kind: column
  min: [0.0, 8.8, 0.0]
  max: [0.5, 9.3, 2.8]
- kind: column
  min: [0.0, 4.2, 0.0]
  max: [0.5, 4.7, 2.8]
- kind: column
  min: [4.9, 0.0, 0.0]
  max: [5.4, 0.5, 2.8]
- kind: column
  min: [4.9, 8.8, 0.0]
  max: [5.4, 9.3, 2.8]
- kind: column
  min: [4.9, 4.2, 0.0]
  max: [5.4, 4.7, 2.8]
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [5.4, 0.4, 2.8]
  role: main
- kind: beam
  min: [0.0, 8.9, 2.0]
  max: [5.4, 9.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.0]
  max: [0.4, 9.3, 2.8]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.0]
  max: [5.4, 9.3, 2.8]
  role: main
- kind: beam
  min: [0.0, 4.2, 2.0]
  max: [5.4, 4.6, 2.8]
  role: main
- kind: beam
  min: [0.0, 3.5, 2.3]
  max: [5.4, 3.8, 2.8]
  role: secondary
- kind: beam
  min: [0.0, 6.8, 2.3]
  max: [5.4, 7.1, 2.8]
  role: secondary
pipes:
- id: p1
  start: [3.85, 9.3, 1.75]
  end: [5.4, 3.45, 0.25]
  diameter: 0.1
